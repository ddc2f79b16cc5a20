#!/usr/bin/python3
"""e/e_dry of a cylinder thrown at a wall against the Stokes number (bench/wall_rebound,
doc/data/wall_rebound_n<cells>[_<tag>].csv: the tag names a variant, e.g. resolved_only), and of a sphere
(bench/wall_rebound --dimension 3, doc/data/wall_rebound_sphere_n<cells>.csv), beside the fit of the sphere
experiments exp(-35/St) (Legendre et al. 2006)."""
import csv, glob, math, os, re
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
fig, ax = plt.subplots(figsize=(6, 4.2))
for i, f in enumerate(sorted(glob.glob(os.path.join(here, "data", "wall_rebound_n*.csv")))):
    n, tag = re.search(r"_n(\d+)(_[a-z_]+)?\.csv", f).groups()
    rows = list(csv.DictReader(open(f)))
    what = "soft contact" + (", " + tag[1:].replace("_", " ") if tag else "")
    ax.semilogx([float(r["St"]) for r in rows], [float(r["e_over_e_dry"]) for r in rows], "o-", color=f"C{i}",
                label=f"dlmfd, {what}, h = a/{int(n) // 2}")
for f in sorted(glob.glob(os.path.join(here, "data", "wall_rebound_sphere_n*.csv"))):
    n = re.search(r"_n(\d+)\.csv", f).group(1)
    rows = [r for r in csv.DictReader(open(f)) if float(r["St"]) >= 1]
    ax.semilogx([float(r["St"]) for r in rows], [float(r["e_over_e_dry"]) for r in rows], "s-", color="k",
                label=f"dlmfd, a sphere (3D), h = a/{int(n) // 2}")
St = [10 ** (k / 20) for k in range(0, 81)]
ax.semilogx(St, [math.exp(-35 / s) for s in St], "k--", lw=0.8, label="spheres: exp(-35/St) (Legendre et al. 2006)")
ax.set_xlabel("St = rho_r Re_p / 9")
ax.set_ylabel("e / e_dry")
ax.set_ylim(-0.05, 1.05)
ax.legend(fontsize=8)
ax.set_title("a cylinder (2D) and a sphere (3D) thrown at a wall", fontsize=10)
fig.tight_layout()
out = os.path.join(here, "figures", "wall_rebound.png")
fig.savefig(out, dpi=110)
print("wrote", out)
