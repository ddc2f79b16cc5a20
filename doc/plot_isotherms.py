#!/usr/bin/python3
"""Isotherms of a run's temperature field with the particle outlines (the
paper's Figs. 10, 15, 17, 19), as a PNG, from what the run writes: the VTU
files of an output step (fluid_<step>.pvtu and its pieces, read here
without VTK) and the particles' positions and radii in particles.csv at that
step. Particles that cross a periodic side are drawn at both ends.

usage: doc/plot_isotherms.py RUN_DIR [--step N] [--levels 16] [--out FILE.png]
                             [--title TEXT] [--field temperature] [--compare EXPR] [--arrows [N]]

--step defaults to the last step in fluid.pvd; --field takes a point field of
the VTU (temperature, pressure, vorticity, or a component: velocity:0).
--compare EXPR (a Python
expression in x and y, e.g. "y") prints the largest difference between the
field and EXPR at the VTU points and exits with 1 if it exceeds 1e-5 times
the field's range: a check of the reader (tests/cli). --arrows draws the
velocity as arrows on an N x N grid over the box (default 32), interpolated
from the VTU (the paper's Fig. 19a)."""
import argparse, base64, csv, math, os, re, struct, sys, zlib
import xml.etree.ElementTree as ET

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.tri as mtri
import numpy as np

NUMPY_TYPES = {"Float32": "<f4", "Float64": "<f8", "Int32": "<i4", "Int64": "<i8", "UInt8": "u1", "UInt32": "<u4"}


def decode(array, header_type="<u4"):
    """The values of a deal.II <DataArray format="binary"> (zlib-compressed, base64)."""
    text = "".join(array.text.split())
    kind = np.dtype(NUMPY_TYPES[array.get("type")])
    first = base64.b64decode(text[:8])                 # holds the number of blocks
    blocks = struct.unpack("<I", first[:4])[0]
    header_bytes = (3 + blocks) * 4
    header_chars = 4 * math.ceil(header_bytes / 3)
    header = struct.unpack("<%dI" % (3 + blocks), base64.b64decode(text[:header_chars])[:header_bytes])
    compressed = base64.b64decode(text[header_chars:])
    sizes, data, start = header[3:], b"", 0
    for size in sizes:
        data += zlib.decompress(compressed[start:start + size])
        start += size
    return np.frombuffer(data, dtype=kind)


def read_piece(file, name):
    field, _, component = name.partition(":")
    piece = ET.parse(file).getroot().find("UnstructuredGrid/Piece")
    points = decode(piece.find("Points/DataArray")).reshape(-1, 3)[:, :2]
    cells = piece.find("Cells")
    connectivity = decode(cells.find("DataArray[@Name='connectivity']"))
    arrays = {a.get("Name"): a for a in piece.find("PointData")}
    if field not in arrays:
        sys.exit("%s: no point field <%s> (it has %s)" % (file, field, ", ".join(arrays)))
    values = decode(arrays[field]).reshape(len(points), -1)
    if values.shape[1] > 1 and not component:
        sys.exit("%s: <%s> has %d components: give one, e.g. %s:0" % (file, field, values.shape[1], field))
    return points, connectivity.reshape(-1, 4), values[:, int(component or 0)]


def steps_of(run):
    pvd = ET.parse(os.path.join(run, "fluid.pvd")).getroot()
    return [(float(d.get("timestep")), d.get("file")) for d in pvd.iter("DataSet")]


parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("run")
parser.add_argument("--step", type=int)
parser.add_argument("--levels", type=int, default=16)
parser.add_argument("--out")
parser.add_argument("--title")
parser.add_argument("--field", default="temperature")
parser.add_argument("--compare")
parser.add_argument("--arrows", type=int, nargs="?", const=32, help="velocity arrows on an N x N grid")
args = parser.parse_args()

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
pvtu = ET.parse(os.path.join(args.run, record)).getroot()


def read_field(name):
    """The points, the Q1 cells and the values of a point field over all pieces."""
    points, quads, values = [], [], []
    for piece in pvtu.iter("Piece"):
        p, q, v = read_piece(os.path.join(args.run, piece.get("Source")), name)
        quads.append(q + sum(len(x) for x in points))
        points.append(p)
        values.append(v)
    return np.concatenate(points), np.concatenate(quads), np.concatenate(values).astype(float)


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
fig, ax = plt.subplots(figsize=(7 * min(2.5, (x1 - x0) / (y1 - y0)) + 1.5, 7))
contours = ax.tricontour(grid, values, levels=args.levels, colors="k", linewidths=0.7)
ax.tricontourf(grid, values, levels=4 * args.levels, cmap="coolwarm", alpha=0.5)
if args.arrows:
    gx, gy = np.meshgrid(np.linspace(x0, x1, args.arrows + 2)[1:-1], np.linspace(y0, y1, args.arrows + 2)[1:-1])
    u = [mtri.LinearTriInterpolator(grid, read_field("velocity:%d" % c)[2])(gx, gy) for c in (0, 1)]
    ax.quiver(gx, gy, u[0], u[1], color="tab:green", width=0.0025)
particles = os.path.join(args.run, "particles.csv")
if os.path.exists(particles):
    for r in csv.DictReader(open(particles)):
        if int(float(r["step"])) != step:
            continue
        x, y, a = float(r["x"]), float(r["y"]), float(r["radius"])
        for shift in (-(x1 - x0), 0., x1 - x0):  # the periodic copies that reach into the box
            if x + shift + a > x0 and x + shift - a < x1:
                ax.add_patch(plt.Circle((x + shift, y), a, fill=False, color="k", lw=1.2))
ax.set_xlim(x0, x1)
ax.set_ylim(y0, y1)
ax.set_aspect("equal")
ax.set_xlabel("x")
ax.set_ylabel("y")
ax.set_title(args.title or "%s, step %d, t = %g" % (args.field, step, time), fontsize=10)
out = args.out or os.path.join(args.run, "%s_%06d.png" % (args.field, step))
fig.tight_layout()
fig.savefig(out, dpi=110)
print("wrote", out)
