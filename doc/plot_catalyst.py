#!/usr/bin/python3
"""Vertical velocity of the catalyst particle against time (paper Fig. 9),
coupled scheme (63)-(65) (Uzawa or primal form) against simple scheme (66)-(67), one panel per
(rho_r, k_r, c_pr), from the particles.csv tables that bench/catalyst_schemes
copies to doc/data/catalyst_<rho>_<k>_<c>_<scheme>_n<cells>_dt<dt>.csv: one
panel per (rho_r, k_r, c_pr), one curve per scheme, mesh and time step.
Where runs with the conduction on the fluid gradient are there (scheme
fluid-gradient), a second figure, catalyst_conduction.png, sets them
against the primal form with the solid mesh's conduction: U_y and the
particle's mean temperature for each mesh."""
import csv, glob, os, re
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
pattern = re.compile(r"catalyst_([0-9.]+)_([0-9.]+)_([0-9.]+)_(coupled|coupled-primal|fluid-gradient|simple)_n([0-9]+)_dt([0-9.e-]+)\.csv$")
runs = {}
for f in glob.glob(os.path.join(here, "data", "catalyst_*_n*_dt*.csv")):
    m = pattern.search(f)
    if m:
        runs.setdefault(m.group(1, 2, 3), {})[m.group(4, 5, 6)] = f
keys = sorted(runs)
columns = min(3, max(1, len(keys)))
rows_of_panels = (len(keys) + columns - 1) // columns
fig, axes = plt.subplots(max(1, rows_of_panels), columns, figsize=(5.5 * columns, 4.2 * max(1, rows_of_panels)),
                         squeeze=False)
for ax in axes.flat[len(keys):]:
    ax.set_visible(False)
for ax, key in zip(axes.flat, keys):
    for (scheme, n, dt), f in sorted(runs[key].items()):
        if scheme == "fluid-gradient":
            continue  # in catalyst_conduction.png
        rows = list(csv.DictReader(open(f)))
        ax.plot([float(r["time"]) for r in rows], [float(r["uy"]) for r in rows], "--" if scheme == "simple" else "-",
                label="%s, h = 1/%s, dt = %s" % (scheme, n, dt))
    ax.set_title("(rho_r, k_r, c_pr) = (%s, %s, %s)" % key)
    ax.set_xlabel("t")
    ax.set_ylabel("U_y")
    ax.grid(alpha=0.3)
    ax.legend()
fig.suptitle("catalyst particle, Re = 40, Gr = 1000, Q_s = 1")
fig.tight_layout()
out = os.path.join(here, "figures", "catalyst_schemes.png")
fig.savefig(out, dpi=110)
print("wrote", out)

# the two forms of the excess conduction, for the sets that have both
both = [k for k in keys if any(s == "fluid-gradient" for s, _, _ in runs[k])]
if both:
    fig, axes = plt.subplots(2, len(both), figsize=(6 * len(both), 8), squeeze=False)
    for c, key in enumerate(both):
        for (scheme, n, dt), f in sorted(runs[key].items(), key=lambda kv: (kv[0][0], int(kv[0][1]))):
            if scheme not in ("coupled-primal", "fluid-gradient"):
                continue
            rows = list(csv.DictReader(open(f)))
            style = dict(ls="-" if scheme == "fluid-gradient" else "--", lw=1.2,
                         color={"8": "C0", "16": "C1", "32": "C2"}.get(n, "k"))
            label = "%s, h = 1/%s, dt = %s" % ("fluid gradient" if scheme == "fluid-gradient" else "solid mesh", n, dt)
            t = [float(r["time"]) for r in rows]
            axes[0][c].plot(t, [float(r["uy"]) for r in rows], label=label, **style)
            axes[1][c].plot(t, [float(r["temperature"]) for r in rows], label=label, **style)
        axes[0][c].set_title("(rho_r, k_r, c_pr) = (%s, %s, %s), coupled primal scheme" % key)
        axes[0][c].set_ylabel("U_y")
        axes[1][c].set_ylabel("mean T_s")
        for ax in axes[:, c]:
            ax.set_xlabel("t")
            ax.grid(alpha=0.3)
        axes[0][c].legend(fontsize=8)
    fig.suptitle("the solid's excess conduction on the solid mesh (dashed) or the fluid gradient (solid)")
    fig.tight_layout()
    out = os.path.join(here, "figures", "catalyst_conduction.png")
    fig.savefig(out, dpi=110)
    print("wrote", out)
