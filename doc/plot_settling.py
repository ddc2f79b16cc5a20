#!/usr/bin/python3
"""Error of the Stokes terminal settling velocity against the wall-corrected
reference drag, per rigidity-multiplier discretisation, against h/a, from
doc/data/settling_stokes_convergence.csv (bench/settling_stokes_convergence)."""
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
