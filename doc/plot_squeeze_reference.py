#!/usr/bin/python3
"""Two cylinders squeezed in the closed 32a box (bench/squeeze_reference,
doc/data/squeeze32_<model>_n<cells>_Re<Re>_dt<dt>.csv): resolved, correction and total F/(mu U) against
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
# the runs at the calibration's Re = 0.1 (the time-step study: plot_resolved_splitting.py)
files = sorted(glob.glob(os.path.join(here, "data", "squeeze32_*_n*_Re0.1_dt*.csv")))
for i, f in enumerate(files):
    model, n, Re, dt = re.search(r"squeeze32_(.+)_n(\d+)_Re([0-9.e-]+)_dt([0-9.e-]+)\.csv", f).groups()
    rows = [r for r in csv.DictReader(open(f)) if float(r["gap_over_a"]) < 3.2]
    g = [float(r["gap_over_a"]) for r in rows]
    label = f"h = a/{int(n) // 2}, Re {Re}, dt {dt}"
    ax.loglog(g, [float(r["total"]) for r in rows], "-", color=f"C{i}", label=f"total, {label}")
    ax.loglog(g, [float(r["resolved"]) for r in rows], ":", color=f"C{i}", label=f"resolved, {label}")
    if ref:
        err = []
        pts = sorted((float(r["gap_over_a"]), float(r["total"])) for r in rows)
        for gr, F in ref:
            if not pts[0][0] <= gr <= pts[-1][0]:
                continue
            k = next(i for i, p in enumerate(pts) if p[0] >= gr)  # linear between the steps around gr
            (g0, F0), (g1, F1) = pts[max(k - 1, 0)], pts[k]
            total = F1 if g1 == g0 else F0 + (F1 - F0) * (gr - g0) / (g1 - g0)
            err.append((gr, total / F - 1))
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
