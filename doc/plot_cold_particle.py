#!/usr/bin/python3
"""Lateral position (x - 2, off the centreline) and terminal Reynolds number
Re_T = Re |U_y| against time for the cold particle in a channel (paper
Fig. 7), one curve per Grashof number, from the particles.csv tables that
bench/cold_particle_sweep copies to doc/data/cold_particle_n<cells>_gr<Gr>_particles.csv
(h = 1/cells in the legend); a _fd suffix marks a run of the finite-difference path."""
import csv, glob, os, re
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
pattern = re.compile(r"cold_particle_n([0-9]+)_gr([0-9.e+-]+?)(_fd)?_particles")
files = sorted(glob.glob(os.path.join(here, "data", "cold_particle_n*_gr*_particles.csv")),
               key=lambda f: (int(pattern.search(f).group(1)), float(pattern.search(f).group(2)), f))
meshes = sorted({int(pattern.search(f).group(1)) for f in files})
# one row per mesh, so that the h = 1/32 runs are not lost among the h = 1/16 ones
fig, axes = plt.subplots(len(meshes), 2, figsize=(11, 4.2 * len(meshes)), squeeze=False)
# one colour per Grashof number on every mesh
grashof = sorted({float(pattern.search(f).group(2)) for f in files})
for f in files:
    n, gr, fd = pattern.search(f).groups()
    colour = "C%d" % (grashof.index(float(gr)) % 10)
    ax_x, ax_re = axes[meshes.index(int(n))]
    rows = list(csv.DictReader(open(f)))
    t = [float(r["time"]) for r in rows]
    label = "Gr = %s%s" % (gr, ", FD" if fd else "")
    ax_x.plot(t, [float(r["x"]) - 2 for r in rows], "--" if fd else "-", color=colour, label=label)
    ax_re.plot(t, [-40.5 * float(r["uy"]) for r in rows], "--" if fd else "-", color=colour, label=label)
for n, (ax_x, ax_re) in zip(meshes, axes):
    ax_re.axhline(21.2, color="k", ls=":", lw=1, label="paper, Gr = 0: 21.2")
    ax_x.axhline(-0.75, color="0.5", ls=":", lw=1, label="paper, Gr = 2000: about 0.75 off")
    ax_x.set_title("h = 1/%d: lateral position" % n, fontsize=10)
    ax_re.set_title("h = 1/%d: Reynolds number" % n, fontsize=10)
    ax_x.set_xlabel("t")
    ax_x.set_ylabel("x - 2 (centreline 0, walls at +-2)")
    ax_re.set_xlabel("t")
    ax_re.set_ylabel("Re |U_y|")
    for ax in (ax_x, ax_re):
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
fig.suptitle("cold particle in a channel, Re = 40.5, rho_r = 1.00232 (h = 1/32: dt = 0.005; h = 1/16: dt = 0.01)")
fig.tight_layout()
out = os.path.join(here, "figures", "cold_particle_lateral_position.png")
fig.savefig(out, dpi=110)
print("wrote", out)
