"""Reading deal.II's VTU output without VTK: the zlib-compressed, base64
<DataArray format="binary"> blocks of fluid_<step>.pvtu's pieces, and the
PVD series. Used by doc/plot_isotherms.py and bench/fluctuating_fluid."""
import base64, math, os, struct, sys, zlib
import xml.etree.ElementTree as ET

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
    """(time, pvtu file) of every output step in RUN/fluid.pvd."""
    pvd = ET.parse(os.path.join(run, "fluid.pvd")).getroot()
    return [(float(d.get("timestep")), d.get("file")) for d in pvd.iter("DataSet")]




def read_pvtu(run, record, name):
    """The points, the Q1 cells and the values of the point field NAME (or
    NAME:component) of the output step RECORD (a file of RUN), all pieces."""
    pvtu = ET.parse(os.path.join(run, record)).getroot()
    points, quads, values = [], [], []
    for piece in pvtu.iter("Piece"):
        p, q, v = read_piece(os.path.join(run, piece.get("Source")), name)
        quads.append(q + sum(len(x) for x in points))
        points.append(p)
        values.append(v)
    return np.concatenate(points), np.concatenate(quads), np.concatenate(values).astype(float)
