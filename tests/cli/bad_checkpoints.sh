#!/usr/bin/env bash
# bad_checkpoints.sh DLMFD PRM WORK [--set ...]...
# What --resume does with checkpoints it cannot use. Each case that cannot
# go on must end with exit code 1 and one line on stderr naming the problem
# (expect_error.sh); an unreadable newest checkpoint is set aside and the
# older one is used.
set -u
dlmfd=$1; prm=$2; work=$3; shift 3
expect=$(dirname "$0")/expect_error.sh
rm -rf "$work"; mkdir -p "$work"
out=$work/run
fail() { echo "FAIL: $*"; exit 1; }
# checkpoints at steps 50 and 100 (the end)
"$dlmfd" "$@" --set "time/end time=0.01" --set "time/checkpoint interval=50" --set "output/output directory=$out" "$prm" > "$work/first.log" || fail "the first run"
[ -d "$out/checkpoint-50" ] && [ -d "$out/checkpoint-100" ] || fail "no checkpoints 50 and 100"

echo "-- a missing output directory"
bash "$expect" "$dlmfd" "no such output directory|$work/none" -- --resume "$@" --set "output/output directory=$work/none" "$prm" || exit 1
echo "-- an output directory without checkpoints"
mkdir -p "$work/empty"
bash "$expect" "$dlmfd" "$work/empty|no checkpoint to resume from" -- --resume "$@" --set "output/output directory=$work/empty" "$prm" || exit 1
echo "-- another mesh size"
bash "$expect" "$dlmfd" "checkpoint-100|geometry/cells per unit length|at the checkpoint|may change only" -- --resume "$@" \
  --set "geometry/cells per unit length=16" --set "output/output directory=$out" "$prm" || exit 1
echo "-- another physics entry"
bash "$expect" "$dlmfd" "checkpoint-100|physics/Grashof number|140845" -- --resume "$@" \
  --set "physics/Grashof number=1e4" --set "output/output directory=$out" "$prm" || exit 1

echo "-- the newest checkpoint truncated: the older one is used"
truncate -s 1000 "$out/checkpoint-100/mesh_fixed.data"
"$dlmfd" --resume "$@" --set "time/end time=0.015" --set "output/output directory=$out" "$prm" > "$work/resumed.log" || fail "resuming from the older checkpoint"
grep -q "mesh_fixed.data has 1000 bytes where the checkpoint recorded" "$work/resumed.log" || fail "no warning naming the truncated file"
grep -q "resuming from $out/checkpoint-50 " "$work/resumed.log" || fail "did not resume from checkpoint-50"
[ -d "$out/checkpoint-100.unreadable" ] || fail "the truncated checkpoint was not set aside"
[ "$(tail -1 "$out/statistics.csv" | cut -d, -f2)" = "150" ] || fail "statistics.csv does not end at step 150"
[ "$(cut -d, -f2 "$out/statistics.csv" | sort | uniq -d | wc -l)" -eq 0 ] || fail "statistics.csv has duplicated steps"
echo "PASS: resumed from checkpoint-50 to step 150"

echo "-- every checkpoint unreadable"
for c in "$out"/checkpoint-*[0-9]; do head -c 100 "$c/state.txt" > "$c/cut" && mv "$c/cut" "$c/state.txt"; done
bash "$expect" "$dlmfd" "no readable checkpoint|checkpoint-150/state.txt has|checkpoint-50/state.txt has" -- --resume "$@" \
  --set "output/output directory=$out" "$prm" || exit 1
echo "-- a checkpoint.txt cut before its end marker"
"$dlmfd" "$@" --set "time/end time=0.005" --set "output/output directory=$work/cut" "$prm" > /dev/null || fail "the short run"
head -n 3 "$work/cut/checkpoint-50/checkpoint.txt" > "$work/cut.txt" && mv "$work/cut.txt" "$work/cut/checkpoint-50/checkpoint.txt"
bash "$expect" "$dlmfd" "no readable checkpoint|checkpoint-50/checkpoint.txt|truncated" -- --resume "$@" \
  --set "output/output directory=$work/cut" "$prm" || exit 1
echo PASS
