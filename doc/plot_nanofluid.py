#!/usr/bin/python3
"""k_e/k_f (83) and k_d/k_f (81) against time in the nanofluid plate system
(paper Fig. 18), one colour per (Re, Pe), from the history table
bench/nanofluid writes (doc/data/nanofluid_<cell>_history.csv); k_e solid,
k_d dashed, with the paper's k_d/k_f of about 1.021; where the table has
k_e_bulk (the cell's mean heat flux over the gradient), its moving mean over
one time unit dash-dotted (the samples themselves fluctuate with the
particles' velocities).

usage: doc/plot_nanofluid.py TABLE [--out FILE.png]"""
import argparse, csv, os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("table")
parser.add_argument("--out", default=os.path.join(here, "figures", "nanofluid.png"))
args = parser.parse_args()
rows = list(csv.DictReader(open(args.table)))
fig, ax = plt.subplots(figsize=(6.5, 4))
for i, case in enumerate(dict.fromkeys((r["Re"], r["Pe"]) for r in rows)):
    t = [float(r["time"]) for r in rows if (r["Re"], r["Pe"]) == case]
    colour = f"C{i}"
    ax.plot(t, [float(r["k_e"]) for r in rows if (r["Re"], r["Pe"]) == case], "-", color=colour, lw=1,
            label=f"k_e, Re = {float(case[0]):g}, Pe = {float(case[1]):g}")
    ax.plot(t, [float(r["k_d"]) for r in rows if (r["Re"], r["Pe"]) == case], "--", color=colour, lw=1, label="k_d")
    bulk = [(tt, float(r["k_e_bulk"])) for tt, r in zip(t, (r for r in rows if (r["Re"], r["Pe"]) == case))
            if r.get("k_e_bulk")]
    if bulk:
        moving = [sum(b for tb, b in bulk if abs(tb - ta) <= 0.5) / sum(1 for tb, b in bulk if abs(tb - ta) <= 0.5)
                  for ta, _ in bulk]
        ax.plot([tb for tb, _ in bulk], moving, "-.", color=colour, lw=1, label="k_e_bulk (moving mean over 1)")
ax.axhline(1.021, color="k", ls=":", lw=0.8, label="the paper's k_d/k_f, 1.021")
ax.set_xlabel("t")
ax.set_ylabel("k / k_f")
ax.set_title(f"Brownian particles, K = 6, k_r = 2, phi = 0.0307 ({os.path.basename(args.table)})", fontsize=9)
ax.legend(fontsize=7, ncol=2)
fig.tight_layout()
fig.savefig(args.out, dpi=110)
