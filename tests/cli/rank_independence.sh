#!/usr/bin/env bash
# rank_independence.sh DLMFD MPIEXEC PRM WORKDIR [--set ...]...
# Runs the case on 1 and on 2 MPI ranks and compares every physics column of
# statistics.csv (all but the iteration counts and the wall time) to 1e-10
# relative (1e-12 absolute for values that are round-off, e.g. max |div u|).
set -eu
dlmfd=$1; mpiexec=$2; prm=$3; work=$4; shift 4
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$work"; mkdir -p "$work"
"$mpiexec" -np 1 "$dlmfd" "$@" --set "output/output directory=$work/np1" "$prm" > "$work/np1.log"
"$mpiexec" -np 2 "$dlmfd" "$@" --set "output/output directory=$work/np2" "$prm" > "$work/np2.log"
python3 - "$work/np1/statistics.csv" "$work/np2/statistics.csv" <<'PY'
import csv, sys
a = list(csv.DictReader(open(sys.argv[1])))
b = list(csv.DictReader(open(sys.argv[2])))
assert len(a) == len(b) and len(a) > 0, f"row counts differ: {len(a)} vs {len(b)}"
skip = {"it_velocity", "it_pressure", "it_temperature", "uzawa_it_velocity", "uzawa_it_temperature", "wall_time"}
worst = (0.0, "")
for ra, rb in zip(a, b):
    for col in ra:
        if col in skip:
            continue
        x, y = float(ra[col]), float(rb[col])
        diff = abs(x - y)
        rel = diff / max(abs(x), abs(y), 1e-300)
        if diff > 1e-12 and rel > 1e-10:
            sys.exit(f"FAIL: step {ra['step']} column {col}: {x!r} (1 rank) vs {y!r} (2 ranks), relative {rel:.2e}")
        if diff > 1e-12:
            worst = max(worst, (rel, col))
print(f"PASS: {len(a)} rows, {len(a[0]) - len(skip)} columns; largest relative difference {worst[0]:.2e} ({worst[1] or 'none'})")
PY
