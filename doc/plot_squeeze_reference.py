#!/usr/bin/python3
"""Two cylinders squeezed in the closed 32a box (bench/squeeze_reference,
doc/data/squeeze32_<model>_n<cells>.csv): resolved, correction and total F/(mu U) against
the gap, beside the converged boundary-integral solution of ../shared/reference, and the
total's relative error."""
import csv, glob, os, re
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
ref_file = os.path.join(here, "..", "..", "shared", "reference", "two_cylinders_squeeze_32a.csv")
ref = [(float(r["g_over_a"]), float(r["F_over_mu_U"])) for r in csv.DictReader(open(ref_file))] \
    if os.path.exists(ref_file) else []
fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.4))
files = sorted(glob.glob(os.path.join(here, "data", "squeeze32_*_n*.csv")))
for i, f in enumerate(files):
    model, n = re.search(r"squeeze32_(.+)_n(\d+)\.csv", f).groups()
    rows = [r for r in csv.DictReader(open(f)) if float(r["gap_over_a"]) < 3.2]
    g = [float(r["gap_over_a"]) for r in rows]
    label = f"{model.replace('-', ' ')}, h = a/{int(n) // 2}"
    ax.loglog(g, [float(r["total"]) for r in rows], "-", color=f"C{i}", label=f"total, {label}")
    ax.loglog(g, [float(r["resolved"]) for r in rows], ":", color=f"C{i}", label=f"resolved, {label}")
    if ref:
        err = []
        for gr, F in ref:
            t = min(rows, key=lambda r: abs(float(r["gap_over_a"]) - gr))
            err.append((gr, float(t["total"]) / F - 1))
        bx.semilogx([e[0] for e in err], [100 * e[1] for e in err], "o-", color=f"C{i}", label=label)
if ref:
    ax.loglog([r[0] for r in ref], [r[1] for r in ref], "k+", label="boundary integral (reference)")
ax.set_xlabel("g / a")
ax.set_ylabel("F / (mu U) on one cylinder")
ax.legend(fontsize=7)
bx.axhspan(-5, 5, color="0.9")
bx.set_xlabel("g / a")
bx.set_ylabel("total / reference - 1 (%)")
bx.legend(fontsize=7)
fig.tight_layout()
out = os.path.join(here, "figures", "squeeze_reference.png")
fig.savefig(out, dpi=110)
print("wrote", out)
