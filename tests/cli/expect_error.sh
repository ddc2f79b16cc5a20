#!/usr/bin/env bash
# expect_error.sh DLMFD EXPECTED -- ARGS...
# Runs "DLMFD ARGS..." and passes if it exits with code 1 and prints exactly
# one line on stderr that contains every '|'-separated piece of EXPECTED.
set -u
dlmfd=$1; expected=$2; shift 3
stderr=$(mktemp)
"$dlmfd" "$@" > /dev/null 2> "$stderr"
code=$?
lines=$(grep -c . "$stderr")
message=$(cat "$stderr"); rm -f "$stderr"
echo "exit code: $code"
echo "stderr: $message"
[ "$code" -eq 1 ] || { echo "FAIL: expected exit code 1"; exit 1; }
[ "$lines" -eq 1 ] || { echo "FAIL: expected one line on stderr, got $lines"; exit 1; }
IFS='|' read -ra pieces <<< "$expected"
for piece in "${pieces[@]}"; do
  case "$message" in
    *"$piece"*) ;;
    *) echo "FAIL: the message does not name <$piece>"; exit 1 ;;
  esac
done
echo PASS
