#!/usr/bin/python3
"""Running means of the plate-system diagnostics of a run (paper Section
4.3.2, Figs. 16 and 18): from RUN_DIR/statistics.csv, the effective
conductivity k_e (83) from the top-plate flux, k_d = 1 + c phi (81)/(84),
c, and the mean top-plate temperature gradient (Nu_top, the heat flux into
the fluid through the top plate over k_f), each with
- its mean over the trailing window of WINDOW time units (the rows with
  t - WINDOW <= time <= t), and
- its mean since --start (the rows with start <= time <= t),
written to RUN_DIR/running_means.csv, the table the plots read.

usage: doc/running_means.py RUN_DIR [--window 5] [--start 0] [--out FILE]"""
import argparse, csv, os, sys

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("run")
parser.add_argument("--window", type=float, default=5.)
parser.add_argument("--start", type=float, default=0.)
parser.add_argument("--out")
args = parser.parse_args()
if args.window <= 0:
    sys.exit("--window must be positive")

rows = list(csv.DictReader(open(os.path.join(args.run, "statistics.csv"))))
quantities = {"k_e": "k_e", "k_d": "k_d", "c": "c", "wall_gradient": "Nu_top"}
if not rows or any(column not in rows[0] for column in quantities.values()):
    sys.exit(args.run + "/statistics.csv has no " + ", ".join(quantities.values()) +
             " columns (a plate system with solid temperatures writes them)")
times = [float(r["time"]) for r in rows]
values = {q: [float(r[c]) for r in rows] for q, c in quantities.items()}
out_rows = []
first = 0      # the first row inside the trailing window
begin = None   # the first row at or after --start
for i, t in enumerate(times):
    while times[first] < t - args.window - 1e-12:
        first += 1
    if begin is None and t >= args.start - 1e-12:
        begin = i
    row = {"time": t, "step": rows[i]["step"]}
    for q, v in values.items():
        row[q] = v[i]
        row[q + "_window_mean"] = sum(v[first:i + 1]) / (i + 1 - first)
        row[q + "_mean_since_start"] = sum(v[begin:i + 1]) / (i + 1 - begin) if begin is not None else ""
    out_rows.append(row)
out = args.out or os.path.join(args.run, "running_means.csv")
with open(out, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(out_rows[0]))
    w.writeheader()
    w.writerows(out_rows)
last = out_rows[-1]
print("wrote %s: %d rows; at t = %g: k_d %.4f (window %.4f), k_e %.4f (window %.4f)" %
      (out, len(out_rows), last["time"], last["k_d"], last["k_d_window_mean"], last["k_e"], last["k_e_window_mean"]))
