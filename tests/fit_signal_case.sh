#!/usr/bin/env bash
# Ctrl-C (SIGINT) or SIGTERM during `drivesweep fit` of a long log: it must exit 130 within half
# a second of the signal, say "interrupted: ", and write nothing (no --out folder). Run by ctest
# (tests/fit_cli_tests.cmake); exit 0 pass, 1 fail.
#
#   fit_signal_case.sh INT|TERM DRIVESWEEP LOG DESIGN WORK_DIR
#
# The long log is LOG (the shipped sprint, time_ms and speed_mph) sampled 1000 times as densely,
# by straight lines between its rows: some 340,000 rows, a fit of tens of seconds.

set -u
signal=$1 drivesweep=$2 log=$3 design=$4 work=$5
source "$(dirname "${BASH_SOURCE[0]}")/support/case_report.sh"
now_ms() { echo $(($(date +%s%N) / 1000000)); }

rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1
densify_log "$log" 1000 >long.csv

"$drivesweep" fit long.csv --design "$design" --no-plots --out out >stdout.txt 2>stderr.txt &
pid=$!
sleep 2  # the log is read (a fraction of a second) and the fit well under way
if ! kill -0 "$pid" 2>/dev/null; then
  fail "drivesweep fit ended before the signal: $(cat stderr.txt)"
else
  sent=$(now_ms)
  kill -s "$signal" "$pid"
  polls=0
  while kill -0 "$pid" 2>/dev/null && ((polls < 1000)); do
    sleep 0.01
    polls=$((polls + 1))
  done
  took=$(($(now_ms) - sent))
  if kill -0 "$pid" 2>/dev/null; then
    kill -s KILL "$pid"
    fail "still running 10 s after SIG$signal; killed"
  fi
  wait "$pid"
  code=$?
  echo "SIG$signal: exit code $code, $took ms after the signal"
  [[ $code -eq 130 ]] || fail "exit code $code after SIG$signal, expected 130"
  ((took <= 500)) || fail "took $took ms after SIG$signal to exit, more than half a second"
  grep -q "^interrupted: the fit stopped after [0-9]* evaluations; nothing was written$" \
    stderr.txt || fail "stderr does not say \"interrupted: the fit stopped ...\": $(cat stderr.txt)"
  [[ ! -e out ]] || fail "out/ was made: $(ls -A out)"
  [[ ! -s stdout.txt ]] || fail "stdout is not empty: $(cat stdout.txt)"
fi

finish
