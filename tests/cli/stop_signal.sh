#!/usr/bin/env bash
# stop_signal.sh DLMFD MPIEXEC NP SIGNAL PRM WORK T_END [--set ...]...
# Runs the case to T_END uninterrupted, and again with SIGNAL sent once the
# run has written its statistics row of step 200: that run must stop with
# exit code 0, say where it stopped and leave a checkpoint there; resumed to
# T_END it must give the uninterrupted run's results bit for bit
# (compare_runs.py). With NP = 1 the signal goes to dlmfd itself, with more
# ranks to mpirun (which forwards SIGUSR1 to the ranks).
set -u
dlmfd=$1; mpiexec=$2; np=$3; signal=$4; prm=$5; work=$6; t_end=$7; shift 7
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$work"; mkdir -p "$work"
if [ "$np" -eq 1 ]; then launch=("$dlmfd"); else launch=("$mpiexec" -np "$np" "$dlmfd"); fi
"${launch[@]}" "$@" --set "time/end time=$t_end" --set "output/output directory=$work/full" "$prm" > "$work/full.log" || { echo "FAIL: the uninterrupted run"; exit 1; }

"${launch[@]}" "$@" --set "time/end time=$t_end" --set "output/output directory=$work/split" "$prm" > "$work/stopped.log" &
pid=$!
for i in $(seq 1 600); do
  grep -q '^[^,]*,200,' "$work/split/statistics.csv" 2>/dev/null && break
  sleep 0.1
done
kill -"$signal" "$pid"
wait "$pid"; code=$?
cat "$work/stopped.log" | grep "stopped by" || { echo "FAIL: no line saying where the run stopped"; exit 1; }
[ "$code" -eq 0 ] || { echo "FAIL: the stopped run exited with $code"; exit 1; }
step=$(sed -n 's/.*stopped by SIG[A-Z0-9]* at step \([0-9]*\),.*/\1/p' "$work/stopped.log")
[ -d "$work/split/checkpoint-$step" ] || { echo "FAIL: no checkpoint-$step"; exit 1; }
last=$(tail -1 "$work/full/statistics.csv" | cut -d, -f2)
[ "$step" -lt "$last" ] || { echo "FAIL: the signal came after the end (step $step)"; exit 1; }

"${launch[@]}" --resume "$@" --set "time/end time=$t_end" --set "output/output directory=$work/split" "$prm" > "$work/resumed.log" || { echo "FAIL: the resumed run"; exit 1; }
python3 "$(dirname "$0")/compare_runs.py" "$work/full" "$work/split" exact
