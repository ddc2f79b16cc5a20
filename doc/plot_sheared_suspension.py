#!/usr/bin/python3
"""The sheared suspension's k_d/k_f (81) and mean top-plate temperature
gradient against time (paper Fig. 16), from the history tables
bench/sheared_suspension_quarter writes
(doc/data/sheared_suspension_quarter_pe<Pe>_kr<k_r>.csv), one colour per
(Pe, k_r), labelled with the table's time step and last time: the
sampled values thin, their running mean over 5 time units thick. The k_d of the same random composite without flow
(doc/data/sheared_suspension_no_flow.csv, bench/sheared_suspension_no_flow)
is the dotted line; at k_r = 1 it is 1 (c = 0).

usage: doc/plot_sheared_suspension.py TABLE... [--no-flow CSV] [--out FILE.png] [--title TEXT]"""
import argparse, csv, os, re
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("tables", nargs="+")
parser.add_argument("--no-flow", default=os.path.join(here, "data", "sheared_suspension_no_flow.csv"))
parser.add_argument("--cell", default="32d x 16d", help="the no-flow row of this cell")
parser.add_argument("--out", default=os.path.join(here, "figures", "sheared_suspension_quarter.png"))
parser.add_argument("--title", default="200 particles in 32d x 16d, phi = 0.307, Re = 0.2, h = a/8")
args = parser.parse_args()

no_flow = None
if os.path.exists(args.no_flow):
    no_flow = {float(r["k_r"]): float(r["k_d"]) for r in csv.DictReader(open(args.no_flow)) if r["cell"] == args.cell}
fig, (ax_kd, ax_wall) = plt.subplots(2, 1, figsize=(6.5, 7), sharex=True)
drawn = set()  # the k_r whose no-flow line is drawn
for i, table in enumerate(args.tables):
    case = re.search(r"pe([0-9.]+)_kr([0-9.]+)", os.path.basename(table))
    if not case:
        raise SystemExit(f"{table}: the name does not carry pe<Pe>_kr<k_r>")
    pe, kr = float(case.group(1)), float(case.group(2))
    rows = list(csv.DictReader(open(table)))
    t = [float(r["time"]) for r in rows]
    dt = float(rows[-1]["time"]) / float(rows[-1]["step"])  # the table's own time step
    colour, label = f"C{i}", f"Pe = {pe:g}, k_r = {kr:g} (dt = {dt:.2g}, to t = {t[-1]:g})"
    ax_kd.plot(t, [float(r["k_d"]) for r in rows], "-", color=colour, lw=0.4, alpha=0.5)
    ax_kd.plot(t, [float(r["k_d_window_mean"]) for r in rows], "-", color=colour, lw=1.6, label=label)
    ax_wall.plot(t, [float(r["Nu_top"]) for r in rows], "-", color=colour, lw=0.4, alpha=0.5)
    ax_wall.plot(t, [float(r["wall_gradient_window_mean"]) for r in rows], "-", color=colour, lw=1.6, label=label)
    reference = 1. if kr == 1 else (no_flow or {}).get(kr)
    if reference is not None and kr not in drawn:
        drawn.add(kr)
        ax_kd.axhline(reference, color="k", ls=":", lw=1, label=f"no flow, k_r = {kr:g}: {reference:.4f}")
ax_kd.set_ylabel("k_d / k_f")
ax_wall.set_ylabel("mean dT/dy on the top plate")
ax_wall.set_xlabel("t (1 / shear rate)")
ax_kd.set_title(args.title, fontsize=9)
for ax in (ax_kd, ax_wall):
    ax.legend(fontsize=7, ncol=2)
    ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(args.out, dpi=120)
print("wrote", args.out)
