#!/usr/bin/python3
"""Plots of the verification report from the CSV tables in doc/data/
(written by doc/regenerate): PNG files in doc/figures/."""
import csv, math, os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
data, figures = os.path.join(here, "data"), os.path.join(here, "figures")
os.makedirs(figures, exist_ok=True)


def table(name):
    with open(os.path.join(data, name)) as f:
        return list(csv.DictReader(f))


# 1. heated cavity: hot- and cold-wall Nusselt number against time
fig, axes = plt.subplots(1, 2, figsize=(10, 4))
for ax, (ra, reference) in zip(axes, [("1e3", 1.118), ("1e5", 4.519)]):
    rows = table(f"heated_cavity_ra{ra}_statistics.csv")
    t = [float(r["time"]) for r in rows]
    hot = [100 * (float(r["Nu_left"]) / reference - 1) for r in rows]
    cold = [100 * (-float(r["Nu_right"]) / reference - 1) for r in rows]
    ax.plot(t, hot, label="hot wall (dlmfd FE, h = 1/64)")
    ax.plot(t, cold, "--", label="cold wall (dlmfd FE, h = 1/64)")
    ax.axhline(0, color="k", lw=0.8, label=f"de Vahl Davis 1983: Nu = {reference}")
    ax.axhspan(-1, 1, color="0.9", label="±1 %")
    ax.set_title(f"heated cavity, Ra = {ra}, Pr = 0.71: final {hot[-1]:+.2f} %")
    ax.set_xlabel("t (units of L²/κ)")
    ax.set_ylabel("mean Nusselt number − reference (%)")
    ax.set_ylim(-5, 5)
    ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(figures, "heated_cavity_nusselt.png"), dpi=120)

# 2. manufactured solution: L2 errors against h
rows = table("convergence.csv")
fig, ax = plt.subplots(figsize=(5.5, 4.5))
for mode, marker in [("gauss/consistent", "o"), ("trapezoidal/lumped", "s")]:
    r = [x for x in rows if x["mode"] == mode]
    h = [float(x["h"]) for x in r]
    ax.loglog(h, [float(x["L2_error_velocity"]) for x in r], marker + "-", label=f"velocity, {mode}")
    ax.loglog(h, [float(x["L2_error_temperature"]) for x in r], marker + "--", label=f"temperature, {mode}")
h = sorted({float(x["h"]) for x in rows})
ax.loglog(h, [2.0 * x * x for x in h], "k:", label="slope 2")
ax.set_xlabel("h")
ax.set_ylabel("L2 error at the steady state")
ax.set_title("manufactured solution (Boussinesq)")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(figures, "convergence.png"), dpi=120)
print("wrote", ", ".join(sorted(os.listdir(figures))))
