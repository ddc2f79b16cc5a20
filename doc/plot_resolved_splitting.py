#!/usr/bin/python3
"""The resolved near-contact force and the fractional step: two cylinders squeezed in the
closed 32a box at h = a/8 (bench/squeeze_reference --cells 16 --reynolds Re --dt-factor f,
doc/data/squeeze32_soft-contact_n16_Re<Re>_dt<dt>.csv), the resolved F/(mu U) against the
gap for each (Re, dt), and at three gaps against Pi = nu V dt^2 / h^3 (V = 0.1, the closing
speed), beside the converged boundary-integral solution of ../shared/reference."""
import csv, glob, math, os, re
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
ref_file = os.path.join(here, "..", "..", "shared", "reference", "two_cylinders_squeeze_32a.csv")
ref = [(float(r["g_over_a"]), float(r["F_over_mu_U"])) for r in csv.DictReader(open(ref_file))] \
    if os.path.exists(ref_file) else []
h, V = 1. / 16, 0.1
runs = []
for f in glob.glob(os.path.join(here, "data", "squeeze32_soft-contact_n16_Re*_dt*.csv")):
    Re, dt = (float(x) for x in re.search(r"_Re([0-9.e-]+)_dt([0-9.e-]+)\.csv", f).groups())
    rows = sorted((float(r["gap_over_a"]), float(r["resolved"])) for r in csv.DictReader(open(f))
                  if float(r["gap_over_a"]) < 3.2)
    runs.append((dt * dt * V / Re / h ** 3, Re, dt, rows))
runs.sort()
fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.4))
for i, (Pi, Re, dt, rows) in enumerate(runs):
    ax.loglog([g for g, _ in rows], [F for _, F in rows], "-", color=plt.cm.viridis(i / max(1, len(runs) - 1)),
              label=f"Re {Re:g}, dt {dt:g}: $\\Pi$ = {Pi:.3g}")
if ref:
    ax.loglog([g for g, _ in ref], [F for _, F in ref], "k--", label="boundary integral (32a box)")
ax.set_xlabel("gap / a")
ax.set_ylabel("resolved F / ($\\mu$ U)")
ax.set_title("h = a/8: the resolved force of each (Re, dt)")
ax.legend(fontsize=7)
for gap, marker in ((0.25, "o"), (0.125, "s"), (0.0625, "^")):
    at = [(Pi, min(rows, key=lambda r: abs(r[0] - gap))[1]) for Pi, _, _, rows in runs]
    bx.semilogx([p for p, _ in at], [F for _, F in at], marker + "-", label=f"g = {gap:g} a")
    exact = min(ref, key=lambda r: abs(r[0] - gap))[1] if ref else None
    if exact:
        bx.axhline(exact, ls=":", color=bx.lines[-1].get_color())
bx.set_xlabel("$\\Pi = \\nu V \\Delta t^2 / h^3$")
bx.set_ylabel("resolved F / ($\\mu$ U)")
bx.set_title("against $\\Pi$ (dotted: the reference at that gap)")
bx.legend(fontsize=8)
for a in (ax, bx):
    a.grid(True, which="both", alpha=0.3)
fig.tight_layout()
fig.savefig(os.path.join(here, "figures", "resolved_splitting.png"), dpi=120)
print("wrote doc/figures/resolved_splitting.png")
