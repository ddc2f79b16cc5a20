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
fig, (ax_x, ax_re) = plt.subplots(1, 2, figsize=(11, 4.5))
for f in files:
    n, gr, fd = pattern.search(f).groups()
    rows = list(csv.DictReader(open(f)))
    t = [float(r["time"]) for r in rows]
    label = "Gr = %s, h = 1/%s%s" % (gr, n, ", FD" if fd else "")
    ax_x.plot(t, [float(r["x"]) - 2 for r in rows], "--" if fd else "-", label=label)
    ax_re.plot(t, [-40.5 * float(r["uy"]) for r in rows], "--" if fd else "-", label=label)
ax_re.axhline(21.2, color="k", ls=":", lw=1, label="paper, Gr = 0: 21.2")
ax_x.set_xlabel("t")
ax_x.set_ylabel("lateral position x - 2 (centreline 0, walls at +-2)")
ax_re.set_xlabel("t")
ax_re.set_ylabel("Re |U_y|")
for ax in (ax_x, ax_re):
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
fig.suptitle("cold particle in a channel, Re = 40.5, rho_r = 1.00232 (h = 1/32: dt = 0.005; h = 1/16: dt = 0.01)")
fig.tight_layout()
out = os.path.join(here, "figures", "cold_particle_lateral_position.png")
fig.savefig(out, dpi=110)
print("wrote", out)
