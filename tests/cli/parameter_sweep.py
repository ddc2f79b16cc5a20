#!/usr/bin/env python3
"""parameter_sweep.py DLMFD BASE_PRM WORKDIR

Walks every entry that `dlmfd --print-parameters=json` lists and gives it
- a value of the wrong type, values out of its range and an empty value
  where that is not allowed: each run must end with exit code 1 and exactly
  one line on stderr that names the entry (no crash, no hang, no trace);
- the limits of its range (a Double or Integer that allows 0, say): a short
  run of BASE_PRM must then either finish (exit 0) or end like a bad value,
  never crash, hang or leave a NaN in its tables.
Entries whose values the pattern cannot check ([Anything], file names) take
their bad values from the table BAD_FREE_TEXT below; an entry missing from
it fails the sweep, so that a new entry cannot escape it.
"""
import concurrent.futures, json, os, re, subprocess, sys

dlmfd, base, work = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(work, exist_ok=True)
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")

# bad values of the entries a pattern cannot check, with what the message must name
BAD_FREE_TEXT = {
    "initial conditions/velocity": ["sin(x", "x; y; 1", ""],
    "initial conditions/pressure": ["sqrt(", "1; 2", ""],
    "initial conditions/temperature": ["1 +", "1; 2", ""],
    "exact solution/velocity": ["cos(", "1", ""],
    "exact solution/pressure": ["tan(", "1; 2", ""],
    "exact solution/temperature": ["1 *", "1; 2", ""],
    "sources/heat source": ["exp(", "1; 2", ""],
    "sources/momentum source": ["x +", "1", ""],
    "particles/particles": ["1, 2", "1, 2, a", "1, 2, 0.5, 0, 0, 0, 0, 0"],
    "particles/particle file": ["no_such_particles.txt"],
    "output/output directory": ["", "/proc/dlmfd_sweep"],
    "particles/collisions/lubrication calibration table": ["no_such_table.csv", "/proc"],
}
for side in ("left", "right", "bottom", "top", "front", "back"):
    BAD_FREE_TEXT[f"boundary conditions/{side}/wall temperature"] = ["1 +", "1; 2", "", "1 + t"]
# free-text entries whose empty value is allowed (and what it means)
EMPTY_ALLOWED = {"particles/particles": "no particles", "particles/particle file": "no file",
                 "particles/collisions/lubrication calibration table": "the compiled-in table"}


def entries(tree, path=""):
    for key, value in tree.items():
        if isinstance(value, dict) and "value" in value and "pattern_description" in value:
            yield path + key, value
        elif isinstance(value, dict):
            yield from entries(value, path + key + "/")


def bad_values(path, pattern):
    """(value, what) pairs the pattern or the code must refuse."""
    if m := re.match(r"\[Double (\S+)\.\.\.(\S+) \(inclusive\)\]", pattern):
        lo, hi = m.groups()
        out = [("fast", "wrong type"), ("", "empty")]
        if lo != "-MAX_DOUBLE":
            out.append((repr(float(lo) - 1 - abs(float(lo))), "below the range"))
        if hi != "MAX_DOUBLE":
            out.append((repr(float(hi) + 1 + abs(float(hi))), "above the range"))
        return out
    if m := re.match(r"\[Integer range (\S+)\.\.\.(\S+) \(inclusive\)\]", pattern):
        lo, hi = m.groups()
        out = [("1.5", "wrong type"), ("", "empty")]
        if lo != "-MAX_INT":
            out.append((str(int(lo) - 1), "below the range"))
        if hi not in ("MAX_INT", "2147483647"):
            out.append((str(int(hi) + 1), "above the range"))
        return out
    if pattern.startswith("[Integer"):
        return [("many", "wrong type"), ("", "empty")]
    if pattern.startswith("[Bool]"):
        return [("maybe", "wrong type"), ("", "empty")]
    if pattern.startswith("[Selection"):
        return [("nonsense", "not a choice"), ("", "empty")]
    if m := re.match(r"\[List of <\[Double.*\]> of length (\d+)\.\.\.(\d+)", pattern):
        lo, hi = int(m.group(1)), int(m.group(2))
        out = [(", ".join(["a"] * max(lo, 1)), "wrong type"), (", ".join(["1"] * (hi + 1)), "too long")]
        if lo > 0:
            out.append(("", "empty"))
        if lo > 1:
            out.append(("1", "too short"))
        return out
    if path in BAD_FREE_TEXT:
        return [(v, "refused") for v in BAD_FREE_TEXT[path] if not (v == "" and path in EMPTY_ALLOWED)]
    sys.exit(f"FAIL: no bad values known for <{path}> with pattern {pattern}; add it to BAD_FREE_TEXT")


def limits(pattern):
    """Values at the inclusive limits of a range that the code must survive."""
    if m := re.match(r"\[Double (\S+)\.\.\.(\S+) \(inclusive\)\]", pattern):
        return [v for v in m.groups() if "MAX" not in v]
    if m := re.match(r"\[Integer range (\S+)\.\.\.(\S+) \(inclusive\)\]", pattern):
        return [v for v in m.groups() if "MAX" not in v and v != "2147483647"]
    return []


def run(args, out_dir, timeout=120):
    try:
        p = subprocess.run([dlmfd, *args, "--set", f"output/output directory={out_dir}", base],
                           capture_output=True, text=True, timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        return None, ""
    return p.returncode, p.stderr


listing = subprocess.run([dlmfd, "--print-parameters=json"], capture_output=True, text=True, env=env, check=True)
all_entries = list(entries(json.loads(listing.stdout)))
jobs = []  # (description, arguments, output directory, kind)
for path, entry in all_entries:
    pattern = entry["pattern_description"]
    for value, what in bad_values(path, pattern):
        if path == "output/output directory":
            jobs.append((path, value, what, [], value, "bad"))
        else:
            jobs.append((path, value, what, ["--set", f"{path}={value}"], None, "bad"))
    for value in limits(pattern):
        jobs.append((path, value, "the range's limit", ["--set", f"{path}={value}"], None, "limit"))


def check(index_job):
    index, (path, value, what, args, out_dir, kind) = index_job
    name = path.rsplit("/", 1)[-1]
    out_dir = out_dir if out_dir is not None else os.path.join(work, f"run{index}")
    code, err = run(args, out_dir)
    lines = [l for l in err.splitlines() if l.strip()]
    where = f"{path} = <{value}> ({what})"
    if code is None:
        return f"{where}: hangs"
    if kind == "bad":
        if code != 1 or len(lines) != 1 or (name not in lines[0] and path not in lines[0]):
            return f"{where}: exit {code}, stderr {lines[:3]}"
    elif code == 0:
        stats = os.path.join(out_dir, "statistics.csv")
        if os.path.exists(stats) and "nan" in open(stats).read().lower():
            return f"{where}: NaN in statistics.csv"
    elif code != 1 or len(lines) != 1:
        return f"{where}: exit {code}, stderr {lines[:3]}"
    return None


with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    failures = [f for f in pool.map(check, enumerate(jobs)) if f]
n_bad = sum(1 for j in jobs if j[5] == "bad")
n_limits = len(jobs) - n_bad
print(f"{len(all_entries)} entries, {n_bad} bad values, {n_limits} range limits")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
