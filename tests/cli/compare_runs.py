#!/usr/bin/env python3
"""compare_runs.py FULL SPLIT TOLERANCE

Compares the output directory of an uninterrupted run (FULL) with that of a
run that was stopped and resumed (SPLIT):
- statistics.csv and particles.csv, every column but the wall time: the same
  rows, the same values (TOLERANCE = exact: the same digits; else the
  relative difference allowed, iteration counts left out);
- the final checkpoints: state.txt without the timers (exact: the same
  hexadecimal digits; else the values to TOLERANCE), and with exact also the
  field data mesh_fixed.data, byte for byte;
- the PVD series, if written: the same records.
Values below 1e-12 in size compare absolutely (round-off: max |div u|, residuals).
"""
import csv, glob, os, sys
full, split, tolerance = sys.argv[1], sys.argv[2], sys.argv[3]
exact = tolerance == "exact"
tol = 0.0 if exact else float(tolerance)

def close(x, y):
    if exact:
        return x == y
    a, b = float(x), float(y)
    # absolute 1e-12 for the values that are round-off (max |div u|, residuals)
    return abs(a - b) <= tol * max(abs(a), abs(b)) or abs(a - b) <= 1e-12

worst = 0.0
def compare_tables(name):
    global worst
    a = list(csv.DictReader(open(os.path.join(full, name))))
    b = list(csv.DictReader(open(os.path.join(split, name))))
    if len(a) != len(b) or len(a) == 0:
        sys.exit(f"FAIL: {name}: {len(a)} rows uninterrupted, {len(b)} resumed")
    for ra, rb in zip(a, b):
        for col in ra:
            if col == "wall_time" or (not exact and col.startswith(("it_", "uzawa_it"))):
                continue
            if not close(ra[col], rb[col]):
                sys.exit(f"FAIL: {name}: step {ra['step']} column {col}: {ra[col]} uninterrupted, {rb[col]} resumed")
            if not exact:
                x, y = float(ra[col]), float(rb[col])
                if abs(x - y) > 1e-12:
                    worst = max(worst, abs(x - y) / max(abs(x), abs(y)))
    return len(a)

rows = compare_tables("statistics.csv")
message = f"statistics.csv: {rows} rows"
if os.path.exists(os.path.join(full, "particles.csv")):
    message += f", particles.csv: {compare_tables('particles.csv')} rows"

def records(file):
    """The records of a state file except the timers: name -> list of values."""
    lines = open(file).read().split("\n")
    out, i = {}, 0
    while i < len(lines) and lines[i] != "end":
        name, kind, count = lines[i].split()
        values = lines[i + 1:i + 1 + int(count)]
        if not name.startswith("timer_"):
            out[name] = values
        i += 1 + int(count)
    return out

last = lambda d: max(glob.glob(os.path.join(d, "checkpoint-*[0-9]")), key=lambda p: int(p.rsplit("-", 1)[1]))
ca, cb = last(full), last(split)
if os.path.basename(ca) != os.path.basename(cb):
    sys.exit(f"FAIL: the last checkpoints differ: {ca} vs {cb}")
ra, rb = records(os.path.join(ca, "state.txt")), records(os.path.join(cb, "state.txt"))
if ra.keys() != rb.keys():
    sys.exit(f"FAIL: state.txt records differ: {sorted(ra)} vs {sorted(rb)}")
n_values = 0
for name in ra:
    if len(ra[name]) != len(rb[name]):
        sys.exit(f"FAIL: state.txt record {name}: {len(ra[name])} vs {len(rb[name])} values")
    for x, y in zip(ra[name], rb[name]):
        if name.endswith("_files"):
            ok = x == y
        elif exact:
            ok = x == y
        else:
            a, b = float.fromhex(x), float.fromhex(y)
            ok = abs(a - b) <= tol * max(abs(a), abs(b), 1e-300) or abs(a - b) < 1e-14
        if not ok:
            sys.exit(f"FAIL: state.txt record {name}: {x} uninterrupted, {y} resumed")
        n_values += 1
message += f"; final state: {n_values} values"
if exact:
    fa, fb = open(os.path.join(ca, "mesh_fixed.data"), "rb").read(), open(os.path.join(cb, "mesh_fixed.data"), "rb").read()
    if fa != fb:
        sys.exit("FAIL: the final field data (mesh_fixed.data) differ")
    message += f", field data {len(fa)} bytes"
for pvd in glob.glob(os.path.join(full, "*.pvd")):
    other = os.path.join(split, os.path.basename(pvd))
    series = lambda f: [l for l in open(f) if not l.startswith("#")]  # without deal.II's time stamp
    if not os.path.exists(other) or series(pvd) != series(other):
        sys.exit(f"FAIL: {os.path.basename(pvd)} differs")
    message += f", {os.path.basename(pvd)} identical"
print(f"PASS ({'bit-identical' if exact else 'relative ' + tolerance + f', largest {worst:.1e}'}): " + message)
