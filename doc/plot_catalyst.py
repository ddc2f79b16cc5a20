#!/usr/bin/python3
"""Vertical velocity of the catalyst particle against time (paper Fig. 9),
coupled scheme (63)-(65) against simple scheme (66)-(67), one panel per
(rho_r, k_r, c_pr), from the particles.csv tables that bench/catalyst_schemes
copies to doc/data/catalyst_<rho>_<k>_<c>_<scheme>_n<cells>.csv."""
import csv, glob, os, re
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
pattern = re.compile(r"catalyst_([0-9.]+)_([0-9.]+)_([0-9.]+)_(coupled|simple)_n([0-9]+)\.csv$")
runs = {}
for f in glob.glob(os.path.join(here, "data", "catalyst_*_n*.csv")):
    m = pattern.search(f)
    if m:
        runs.setdefault(m.group(1, 2, 3, 5), {})[m.group(4)] = f
keys = sorted(runs)
fig, axes = plt.subplots(1, max(1, len(keys)), figsize=(5.5 * max(1, len(keys)), 4.2), squeeze=False)
for ax, key in zip(axes[0], keys):
    for scheme, style in (("coupled", "-"), ("simple", "--")):
        if scheme in runs[key]:
            rows = list(csv.DictReader(open(runs[key][scheme])))
            ax.plot([float(r["time"]) for r in rows], [float(r["uy"]) for r in rows], style, label=scheme)
    ax.set_title("(rho_r, k_r, c_pr) = (%s, %s, %s), h = 1/%s" % key)
    ax.set_xlabel("t")
    ax.set_ylabel("U_y")
    ax.grid(alpha=0.3)
    ax.legend()
fig.suptitle("catalyst particle, Re = 40, Gr = 1000, Q_s = 1")
fig.tight_layout()
out = os.path.join(here, "figures", "catalyst_schemes.png")
fig.savefig(out, dpi=110)
print("wrote", out)
