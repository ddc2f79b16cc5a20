#!/usr/bin/python3
"""The paper's Fig. 5 for dlmfd: local Nusselt numbers along the side walls
of the eccentric-cylinder case, from the wall_nusselt.csv tables that
bench/eccentric_cylinder_convergence copies to doc/data/ (one curve per mesh).

usage: doc/plot_eccentric_cylinder.py [down|up]"""
import csv, glob, os, re, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
tag = sys.argv[1] if len(sys.argv) > 1 else "down"
files = sorted(glob.glob(os.path.join(here, "data", f"eccentric_cylinder_{tag}_*_wall_nusselt.csv")),
               key=lambda f: int(re.search(r"_(\d+)_wall", f).group(1)))
if not files:
    sys.exit(f"no doc/data/eccentric_cylinder_{tag}_*_wall_nusselt.csv: run bench/eccentric_cylinder_convergence")
fig, axes = plt.subplots(1, 2, figsize=(10, 4.5), sharey=True)
for f in files:
    n = re.search(r"_(\d+)_wall", f).group(1)
    rows = list(csv.DictReader(open(f)))
    y = [float(r["y"]) for r in rows]
    # heat leaving the fluid through the cold walls: -Nu in dlmfd's convention
    axes[0].plot([-float(r["Nu_left"]) for r in rows], y, label=f"h = 1/{n}")
    axes[1].plot([-float(r["Nu_right"]) for r in rows], y, label=f"h = 1/{n}")
for ax, side in zip(axes, ["left", "right"]):
    ax.set_xlabel(f"local Nusselt number, {side} wall")
    ax.set_title(f"eccentric cylinder ({tag}), Ra = 1e6, Pr = 10")
    ax.legend()
axes[0].set_ylabel("y")
fig.tight_layout()
out = os.path.join(here, "figures", f"eccentric_cylinder_{tag}_wall_nusselt.png")
fig.savefig(out, dpi=120)
print("wrote", out)
