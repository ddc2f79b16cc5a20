#!/usr/bin/python3
"""The steady c of one free particle in the sheared Couette cell against Pe
(paper Fig. 14), one curve per series (Re = 0.2; Pr = 10) and per table
bench/sheared_particle_sweep writes (doc/data/sheared_particle_sweep_n<cells>.csv,
one per mesh: solid lines for the first, dashed for the next), with the
dilute c = 2 (k_r - 1)/(k_r + 1) of k_r = 5 without flow.

usage: doc/plot_sheared_particle.py TABLE [TABLE ...] [--out FILE.png]"""
import argparse, csv, os, re
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("tables", nargs="+")
parser.add_argument("--out", default=os.path.join(here, "figures", "sheared_particle_c_vs_pe.png"))
args = parser.parse_args()
fig, ax = plt.subplots(figsize=(6, 4))
colours = {}
for i, table in enumerate(args.tables):
    rows = list(csv.DictReader(open(table)))
    cells = re.search(r"_n(\d+)\.csv$", table)
    mesh = f", h = a/{int(cells.group(1)) // 2}" if cells else ""  # d = 1: a/h is half the cells per unit length
    for series in dict.fromkeys(r["series"] for r in rows):
        points = sorted((float(r["Pe"]), float(r["c"])) for r in rows if r["series"] == series)
        label = (f"Re = {series[2:]}" if series.startswith("re") else f"Pr = {series[2:]}") + mesh
        colour = colours.setdefault(series, f"C{len(colours)}")
        ax.semilogx([p for p, _ in points], [c for _, c in points], "o" + ("-", "--", ":")[min(i, 2)],
                    color=colour, mfc="none" if i else colour, label=label)
ax.axhline(2 * (5 - 1) / (5 + 1), color="k", ls=":", lw=0.8, label="no flow, dilute: 2(k_r-1)/(k_r+1)")
ax.set_xlabel("Pe")
ax.set_ylabel("c")
ax.set_title("one particle, k_r = 5, sheared cell 16d x 16d", fontsize=9)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(args.out, dpi=110)
print("wrote", args.out)
