#!/usr/bin/python3
"""Vertical velocity of the catalyst particle against time (paper Fig. 9),
coupled scheme (63)-(65) (Uzawa or primal form) against simple scheme (66)-(67), one panel per
(rho_r, k_r, c_pr), from the particles.csv tables that bench/catalyst_schemes
copies to doc/data/catalyst_<rho>_<k>_<c>_<scheme>_n<cells>_dt<dt>.csv: one
panel per (rho_r, k_r, c_pr), one curve per scheme, mesh and time step."""
import csv, glob, os, re
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
pattern = re.compile(r"catalyst_([0-9.]+)_([0-9.]+)_([0-9.]+)_(coupled|coupled-primal|simple)_n([0-9]+)_dt([0-9.e-]+)\.csv$")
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
