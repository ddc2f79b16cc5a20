#!/usr/bin/python3
"""Error of the Stokes terminal settling velocity against the wall-corrected
reference drag, per rigidity-multiplier discretisation, against h/a, from
doc/data/settling_stokes_convergence.csv (bench/settling_stokes_convergence);
and, where doc/data/settling_stokes_confinement.csv is there
(bench/settling_stokes_confinement), the same error against h/a for each
confinement k = a/(half width); and, where doc/data/settling_stokes_time_step.csv
is there (bench/settling_stokes_time_step), that error split into the
mesh's and the time step's parts."""
import csv, os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
rows = list(csv.DictReader(open(os.path.join(here, "data", "settling_stokes_convergence.csv"))))
fig, ax = plt.subplots(figsize=(6, 4.5))
for name in dict.fromkeys(r["multiplier"] for r in rows):
    sel = [r for r in rows if r["multiplier"] == name]
    ax.plot([float(r["h_over_a"]) for r in sel], [float(r["error_percent"]) for r in sel], "o-", label=name)
ax.axhspan(-1, 1, color="0.9", label="+-1 % (the paper at h = a/8)")
ax.axhline(0, color="k", lw=0.8)
ax.set_xscale("log", base=2)
ax.set_xlabel("h / a")
ax.set_ylabel("error of U_T against the reference drag [%]")
ax.set_title("Stokes settling midway between walls 8a apart")
ax.legend(fontsize=8)
fig.tight_layout()
out = os.path.join(here, "figures", "settling_stokes_convergence.png")
fig.savefig(out, dpi=110)
print("wrote", out)

def finish_error_figure(fig, ax, ylabel, title, name, legend_size):
    """Log-log error against h/a with the 1 % line and h = a/8 marked; saved as figures/name."""
    ax.axhline(1, color="0.6", lw=0.8, ls="--", label="1 %")
    ax.axvline(1 / 8, color="0.8", lw=0.8)
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("h / a")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=legend_size)
    fig.tight_layout()
    out = os.path.join(here, "figures", name)
    fig.savefig(out, dpi=110)
    print("wrote", out)


confinement = os.path.join(here, "data", "settling_stokes_confinement.csv")
if os.path.exists(confinement):
    rows = list(csv.DictReader(open(confinement)))
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for k in dict.fromkeys(r["k"] for r in rows):
        sel = [r for r in rows if r["k"] == k]
        ax.plot([float(r["h_over_a"]) for r in sel], [abs(float(r["error_percent"])) for r in sel], "o-",
                label="k = %g (%s)" % (float(k), sel[0]["reference"]))
    h = [1 / 32, 1 / 4]
    ax.plot(h, [0.3 * (x * 8) ** 2 for x in h], "k:", lw=1, label="slope 2")
    finish_error_figure(fig, ax, "|error of U_T| [%]", "Stokes settling against the confinement (%s multiplier "
                        "quadrature)" % rows[0]["multiplier_quadrature"], "settling_stokes_confinement.png", 8)

time_step = os.path.join(here, "data", "settling_stokes_time_step.csv")
if os.path.exists(time_step):  # bench/settling_stokes_time_step: the error split into mesh and time step
    rows = list(csv.DictReader(open(time_step)))
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for i, k in enumerate(dict.fromkeys(r["k"] for r in rows)):
        sel = [r for r in rows if r["k"] == k]
        h = [1 / float(r["a_over_h"]) for r in sel]
        colour = "C%d" % {0.125: 0, 0.25: 1, 0.375: 2, 0.5: 3}.get(float(k), i)  # as in the confinement figure
        part = lambda key: [abs(float(r[key])) for r in sel]
        ax.plot(h, part("error_percent_first_order"), "o-", color=colour, label="k = %g: both, dt = 0.01" % float(k))
        # the time-step error taken as first order and as order 1/2 bracket each part
        ax.fill_between(h, part("error_h_percent_first_order"), part("error_h_percent_half_order"), color=colour,
                        alpha=0.3, label="k = %g: the mesh's (dt -> 0)" % float(k))
        ax.fill_between(h, part("error_dt_percent_first_order"), part("error_dt_percent_half_order"), color=colour,
                        alpha=0.3, hatch="//", label="k = %g: the time step's at dt = 0.01" % float(k))
    finish_error_figure(fig, ax, "|error of U_T| against the h, dt -> 0 limit [%]",
                        "Confined settling: the mesh's and the time step's errors", "settling_stokes_time_step.png", 7)
