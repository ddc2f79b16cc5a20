#!/usr/bin/python3
"""Isotherms of a run's temperature field with the particle outlines (the
paper's Figs. 10, 15, 17, 19), as a PNG, from what the run writes: the VTU
files of an output step (fluid_<step>.pvtu and its pieces, read here
without VTK) and the particles' positions and radii in particles.csv at that
step. Particles that cross a periodic side are drawn at both ends.

usage: doc/plot_isotherms.py RUN_DIR [--step N] [--levels 16 | --increment DT] [--window X0,X1,Y0,Y1]
                             [--out FILE.png] [--title TEXT] [--field temperature] [--compare EXPR] [--arrows [N]]

--step defaults to the last step in fluid.pvd; --field takes a point field of
the VTU (temperature, pressure, vorticity, or a component: velocity:0).
--compare EXPR (a Python
expression in x and y, e.g. "y") prints the largest difference between the
field and EXPR at the VTU points and exits with 1 if it exceeds 1e-5 times
the field's range: a check of the reader (tests/cli). --arrows draws the
velocity as arrows at about N x N of the mesh nodes (default 32; the
paper's Fig. 19a). --increment DT draws a contour at every multiple of DT
instead of --levels contours (Fig. 15: 0.163), --window a part of the
domain only (the close-up of a particle). The VTU reader is doc/vtu.py."""
import argparse, csv, math, os, re, sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.tri as mtri
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vtu import read_pvtu, steps_of  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("run")
parser.add_argument("--step", type=int)
parser.add_argument("--levels", type=int, default=16)
parser.add_argument("--increment", type=float, help="a contour at every multiple of INCREMENT")
parser.add_argument("--window", help="X0,X1,Y0,Y1: draw this part of the domain")
parser.add_argument("--out")
parser.add_argument("--title")
parser.add_argument("--field", default="temperature")
parser.add_argument("--compare")
parser.add_argument("--arrows", type=int, nargs="?", const=32, help="velocity arrows on an N x N grid")
args = parser.parse_args()
if args.increment is not None and not args.increment > 0:
    sys.exit("--increment must be positive, not %g" % args.increment)
window = None
if args.window:
    try:
        window = [float(v) for v in args.window.split(",")]
    except ValueError:
        window = []
    if len(window) != 4 or not (window[0] < window[1] and window[2] < window[3]):
        sys.exit("--window takes X0,X1,Y0,Y1 with X0 < X1 and Y0 < Y1, not " + args.window)

series = steps_of(args.run)
if not series:
    sys.exit(args.run + "/fluid.pvd lists no output step")
if args.step is None:
    time, record = series[-1]
else:
    matches = [(t, f) for t, f in series if re.search(r"_0*%d\.pvtu$" % args.step, f)]
    if not matches:
        sys.exit("%s: no VTU output at step %d (fluid.pvd has %d steps)" % (args.run, args.step, len(series)))
    time, record = matches[0]
step = int(re.search(r"_([0-9]+)\.pvtu$", record).group(1))


def read_field(name):
    return read_pvtu(args.run, record, name)


points, quads, values = read_field(args.field)

if args.compare:
    x, y = points[:, 0], points[:, 1]
    expected = eval(args.compare, {"np": np, "math": math}, {"x": x, "y": y}) * np.ones_like(x)
    difference = np.max(np.abs(values - expected))
    scale = max(np.ptp(values), np.max(np.abs(values)), 1e-300)
    print("largest |%s - (%s)| at %d points: %.3e (%.1e of the field's size)" %
          (args.field, args.compare, len(x), difference, difference / scale))
    sys.exit(0 if difference <= 1e-5 * scale else 1)

# each Q1 patch as two triangles
triangles = np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
grid = mtri.Triangulation(points[:, 0], points[:, 1], triangles)
x0, x1 = points[:, 0].min(), points[:, 0].max()
y0, y1 = points[:, 1].min(), points[:, 1].max()
wx0, wx1, wy0, wy1 = window or (x0, x1, y0, y1)
shown = (points[:, 0] >= wx0) & (points[:, 0] <= wx1) & (points[:, 1] >= wy0) & (points[:, 1] <= wy1)
if not shown.any():
    sys.exit("--window %s holds no mesh node of the domain [%g, %g] x [%g, %g]" % (args.window, x0, x1, y0, y1))
lines, fill = args.levels, 4 * args.levels
if args.increment or window:
    low, high = values[shown].min(), values[shown].max()
    lines = (np.arange(np.ceil(low / args.increment), np.floor(high / args.increment) + 1) * args.increment
             if args.increment else np.linspace(low, high, args.levels + 2)[1:-1])
    fill = np.linspace(low, high, 4 * max(len(lines), 4) + 1) if high > low else 1
    if len(lines) == 0:  # the field in the window lies between two contours: colours only
        print("plot_isotherms: no isotherm within the window's range [%g, %g]; colours only" % (low, high))
fig, ax = plt.subplots(figsize=(7 * min(2.5, (wx1 - wx0) / (wy1 - wy0)) + 1.5, 7))
if len(np.atleast_1d(lines)):
    ax.tricontour(grid, values, levels=lines, colors="k", linewidths=0.7)
ax.tricontourf(grid, values, levels=fill, cmap="coolwarm", alpha=0.5)
if args.arrows:
    # the VTU points are the nodes of the uniform mesh (each piece repeats
    # its boundary nodes): the velocity on the node grid, every k-th node
    h = np.min(np.diff(np.unique(np.round(points[:, 0], 9))))
    I, J = np.rint((points[:, 0] - x0) / h).astype(int), np.rint((points[:, 1] - y0) / h).astype(int)
    u = np.zeros((2, I.max() + 1, J.max() + 1))
    for c in (0, 1):
        u[c, I, J] = read_field("velocity:%d" % c)[2]
    k = max(1, round((I.max() + 1) / args.arrows))
    gi, gj = np.meshgrid(np.arange(k // 2, I.max() + 1, k), np.arange(k // 2, J.max() + 1, k), indexing="ij")
    ax.quiver(x0 + gi * h, y0 + gj * h, u[0, gi, gj], u[1, gi, gj], color="tab:green", width=0.0025)
particles = os.path.join(args.run, "particles.csv")
if os.path.exists(particles):
    for r in csv.DictReader(open(particles)):
        if int(float(r["step"])) != step:
            continue
        x, y, a = float(r["x"]), float(r["y"]), float(r["radius"])
        for shift in (-(x1 - x0), 0., x1 - x0):  # the periodic copies that reach into the box
            if x + shift + a > x0 and x + shift - a < x1:
                ax.add_patch(plt.Circle((x + shift, y), a, fill=False, color="k", lw=1.2))
ax.set_xlim(wx0, wx1)
ax.set_ylim(wy0, wy1)
ax.set_aspect("equal")
ax.set_xlabel("x")
ax.set_ylabel("y")
ax.set_title(args.title or "%s, step %d, t = %g" % (args.field, step, time), fontsize=10)
out = args.out or os.path.join(args.run, "%s_%06d.png" % (args.field, step))
fig.tight_layout()
fig.savefig(out, dpi=110)
print("wrote", out)
