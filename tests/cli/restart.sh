#!/usr/bin/env bash
# restart.sh DLMFD MPIEXEC PRM WORK NP_FULL NP_FIRST NP_RESUME T_HALF T_END TOLERANCE [--set ...]...
# Runs the case to T_END on NP_FULL ranks, and to T_HALF on NP_FIRST ranks
# followed by --resume to T_END on NP_RESUME ranks, then compares the two
# (compare_runs.py: the tables, the final checkpoints, the PVD series).
set -eu
dlmfd=$1; mpiexec=$2; prm=$3; work=$4; np_full=$5; np_first=$6; np_resume=$7; t_half=$8; t_end=$9; tolerance=${10}
shift 10
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$work"; mkdir -p "$work"
run() { local np=$1; shift; "$mpiexec" -np "$np" "$dlmfd" "$@"; }
run "$np_full" "$@" --set "time/end time=$t_end" --set "output/output directory=$work/full" "$prm" > "$work/full.log"
run "$np_first" "$@" --set "time/end time=$t_half" --set "output/output directory=$work/split" "$prm" > "$work/first.log"
run "$np_resume" --resume "$@" --set "time/end time=$t_end" --set "output/output directory=$work/split" "$prm" > "$work/resume.log"
grep -q "resuming from" "$work/resume.log" || { echo "FAIL: the second run did not resume"; exit 1; }
python3 "$(dirname "$0")/compare_runs.py" "$work/full" "$work/split" "$tolerance"
