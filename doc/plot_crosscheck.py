#!/usr/bin/python3
"""FE <-> FD cross-check plots (bench/crosscheck): the time series that
matter for a case, FD against the FE path (trapezoidal + lumped, and Gauss +
consistent), on both meshes, from doc/data/crosscheck_<name>_n<cells>_<variant>_*.csv.
usage: doc/plot_crosscheck.py NAME"""
import csv, glob, os, re, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
name = sys.argv[1]
pattern = re.compile(r"crosscheck_%s_n([0-9]+)_(fd|fe-lumped|fe)_(statistics|particles)\.csv$" % re.escape(name))
runs = {}
for f in glob.glob(os.path.join(here, "data", "crosscheck_%s_n*_*.csv" % name)):
    m = pattern.search(f)
    if m:
        runs.setdefault((int(m.group(1)), m.group(2)), {})[m.group(3)] = list(csv.DictReader(open(f)))
if not runs:
    sys.exit("no tables for " + name)
any_run = next(iter(runs.values()))
series = []
for c in ("Nu_left", "Nu_bottom", "k_e"):
    if c in any_run["statistics"][0] and any(abs(float(r[c])) > 1e-8 for r in any_run["statistics"]):
        series.append(("statistics", c))
if "particles" in any_run:
    for c in ("uy", "y", "x", "temperature"):
        if any(abs(float(r[c]) - float(any_run["particles"][0][c])) > 1e-9 for r in any_run["particles"]):
            series.append(("particles", c))
if not series:
    series = [("statistics", "kinetic_energy")]
fig, axes = plt.subplots(2, len(series), figsize=(5 * len(series), 7.5), squeeze=False)
style = {"fd": "-", "fe-lumped": ":", "fe": "--"}
for ax, (table, column) in zip(axes[1], series):
    # the differences FD - FE at the output steps both runs have
    for (n, v), tables in sorted(runs.items()):
        if v == "fd" or table not in tables or (n, "fd") not in runs:
            continue
        fd = {(r["time"], r.get("particle", "0")): float(r[column]) for r in runs[(n, "fd")][table]}
        pairs = [(float(r["time"]), abs(fd[(r["time"], r.get("particle", "0"))] - float(r[column])))
                 for r in tables[table] if (r["time"], r.get("particle", "0")) in fd]
        pairs = [(t, d) for t, d in pairs if d > 0]
        if pairs:
            ax.semilogy([t for t, _ in pairs], [d for _, d in pairs], style[v], label="|FD - %s|, h = 1/%d" % (v, n))
    ax.set_xlabel("t")
    ax.set_ylabel("difference")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
for ax, (table, column) in zip(axes[0], series):
    for (n, v), tables in sorted(runs.items()):
        if table not in tables:
            continue
        rows = tables[table]
        ax.plot([float(r["time"]) for r in rows], [float(r[column]) for r in rows], style[v],
                label="%s, h = 1/%d" % (v.upper() if v == "fd" else v, n))
    ax.set_xlabel("t")
    ax.set_ylabel(column if table == "statistics" else "particle " + column)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
fig.suptitle("FE / FD cross-check: " + name)
fig.tight_layout()
out = os.path.join(here, "figures", "crosscheck_%s.png" % name)
fig.savefig(out, dpi=100)
print("wrote", out)
