#!/usr/bin/env bash
# Command-line checks that need what a cmake -P script cannot do: send a signal to a
# running drivesweep and time its exit, or run drivesweep as an unprivileged user. Run by ctest
# (tests/run_outputs_cli_tests.cmake); exit 0 pass, 1 fail, 77 skipped (SKIP_RETURN_CODE).
#
#   signal_and_permission_cases.sh signal INT|TERM DRIVESWEEP STUDY WORK_DIR
#       `run STUDY --no-prune --jobs 2 --out out`, the signal once it is sweeping (or searching,
#       for an NLopt study, which ignores --no-prune and --jobs): it must exit
#       130 within 1 s of the signal, with out/results.json (valid JSON, "interrupted": true),
#       results.csv and report.md, and no temporary file left in out/.
#   signal_and_permission_cases.sh signal_while_plotting DRIVESWEEP STUDY WORK_DIR
#       `run STUDY --out out` (a study that asks for plots) with a plot script that only sleeps,
#       SIGINT once it runs: exit 130 within 1 s, "interrupted: while drawing the plots", the
#       tables written whole (results.json "interrupted": false: the sweep was complete), no
#       PNG, no staging folder, and the script's process gone.
#   signal_and_permission_cases.sh unreadable_study DRIVESWEEP WORK_DIR
#   signal_and_permission_cases.sh unreadable_template DRIVESWEEP TEMPLATE WORK_DIR
#       a study / template of mode 000: exit 2, "FILE: cannot open: permission denied", nothing
#       written.
#   signal_and_permission_cases.sh unwritable_out DRIVESWEEP STUDY WORK_DIR
#       --out an existing folder of mode 555, and a folder to create inside it: exit 3 at once
#       (STUDY is one that sweeps for hours with --no-prune), the folder left empty.
#
# As root, permissions do not stop reading or writing, so the unprivileged cases run drivesweep
# as user and group 65534 (nobody) through `setpriv`; they are skipped when that is impossible.

set -u
source "$(dirname "${BASH_SOURCE[0]}")/support/case_report.sh"
skip() {
  echo "SKIPPED: $*"
  exit "$SKIP"
}
now_ms() { echo $(($(date +%s%N) / 1000000)); }
python() {
  if [[ -x /usr/bin/python3 ]]; then /usr/bin/python3 "$@"; else python3 "$@"; fi
}

fresh_dir() {
  rm -rf "$1"
  mkdir -p "$1"
  chmod 755 "$1"
}

# Sets RUN_AS: the command prefix that makes permissions bite (empty when not root).
choose_unprivileged_runner() {
  local drivesweep=$1
  if [[ $(id -u) -ne 0 ]]; then
    RUN_AS=()
    return
  fi
  command -v setpriv >/dev/null || skip "running as root and setpriv is not installed"
  RUN_AS=(setpriv --reuid=65534 --regid=65534 --clear-groups)
  "${RUN_AS[@]}" true 2>/dev/null || skip "running as root and setpriv cannot switch to uid 65534"
  "${RUN_AS[@]}" test -x "$drivesweep" ||
    skip "uid 65534 cannot run $drivesweep (a folder above it is not searchable)"
}

# Runs drivesweep "$@" in the current folder; sets EXIT, OUT, ERR and ELAPSED_MS.
run_captured() {
  local start
  start=$(now_ms)
  "$@" >stdout.txt 2>stderr.txt
  EXIT=$?
  ELAPSED_MS=$(($(now_ms) - start))
  OUT=$(cat stdout.txt)
  ERR=$(cat stderr.txt)
  rm -f stdout.txt stderr.txt
}

expect_error() {  # CODE WHAT FRAGMENT: exit CODE, nothing on stdout, the fragment on stderr
  local code=$1 what=$2 fragment=$3
  [[ $EXIT -eq $code ]] || fail "$what: exit code $EXIT, expected $code (stderr: $ERR)"
  [[ -z $OUT ]] || fail "$what: stdout is not empty: $OUT"
  [[ $ERR == *"$fragment"* ]] || fail "$what: stderr lacks \"$fragment\": $ERR"
  [[ $ERR =~ ^error:\  ]] || fail "$what: stderr does not start with \"error: \": $ERR"
}

# signal_expecting_130 PID SIGNAL LABEL: sends SIGNAL to the drivesweep started as PID (a child
# of this shell) and waits 10 s at most for it (the rule is 1 s; past 10 s it is killed and the
# case fails); it must exit 130 within 1 s of the signal.
signal_expecting_130() {
  local pid=$1 signal=$2 label=$3
  local sent
  sent=$(now_ms)
  kill -s "$signal" "$pid"
  local polls=0
  while kill -0 "$pid" 2>/dev/null && ((polls < 1000)); do
    sleep 0.01
    polls=$((polls + 1))
  done
  local took=$(($(now_ms) - sent))
  if kill -0 "$pid" 2>/dev/null; then
    kill -s KILL "$pid"
    fail "still running 10 s after SIG$signal; killed"
  fi
  wait "$pid"
  local code=$?
  echo "$label: exit code $code, $took ms after the signal"
  [[ $code -eq 130 ]] || fail "exit code $code after SIG$signal, expected 130"
  ((took <= 1000)) || fail "took $took ms after SIG$signal to exit, more than 1 s"
}

case_signal() {
  local signal=$1 drivesweep=$2 study=$3 work=$4
  fresh_dir "$work"
  cd "$work" || exit 1
  # The signal goes to drivesweep itself (no wrapper in between); every wait below is bounded.
  "$drivesweep" run "$study" --no-prune --jobs 2 --out out --quiet >stdout.txt 2>stderr.txt &
  local pid=$!
  # The output folder is made just before the sweep starts (and the handler is installed).
  local waited=0
  while [[ ! -d out ]] && ((waited < 200)) && kill -0 "$pid" 2>/dev/null; do
    sleep 0.05
    waited=$((waited + 1))
  done
  [[ -d out ]] || fail "out/ was not created within 10 s"
  sleep 1  # well into the sweep, which takes hours without pruning
  kill -0 "$pid" 2>/dev/null || fail "drivesweep ended before the signal: $(cat stderr.txt)"
  signal_expecting_130 "$pid" "$signal" "SIG$signal"
  grep -q "^interrupted: " stderr.txt || fail "stderr does not say \"interrupted: \": $(cat stderr.txt)"

  for f in results.json results.csv report.md; do
    [[ -f out/$f ]] || fail "out/$f was not written"
  done
  if [[ -f out/results.json ]]; then
    python - out/results.json <<'EOF' || fail "out/results.json is not valid JSON with \"interrupted\": true"
import json, sys
doc = json.load(open(sys.argv[1]))
sys.exit(0 if doc.get("interrupted") is True else 1)
EOF
    grep -q '"interrupted": true' out/results.json ||
      fail "out/results.json lacks the literal \"interrupted\": true"
  fi
  if [[ -f out/results.csv ]]; then
    head -n 1 out/results.csv | grep -q '^rank,' || fail "out/results.csv has no header line"
  fi
  if [[ -f out/report.md ]]; then
    grep -q "The run was interrupted" out/report.md || fail "out/report.md does not say it was interrupted"
  fi
  # Nothing else: no temporary file, no staging folder (OutputSet's .drivesweep-staging-XXXXXX);
  # the manifest (.drivesweep-files) lists what the run wrote.
  local extra
  extra=$(cd out && ls -A | grep -v -x -e results.json -e results.csv -e report.md \
    -e .drivesweep-files)
  [[ -z $extra ]] || fail "out/ holds files a run does not write: $extra"
  finish
}

case_signal_while_plotting() {
  local drivesweep=$1 study=$2 work=$3
  fresh_dir "$work"
  cd "$work" || exit 1
  # The "interpreter" is sh and the "plot script" says it started, then sleeps as itself.
  printf 'echo $$ >started\nexec sleep 60\n' >slow_plot.sh
  DRIVESWEEP_PYTHON=/bin/sh DRIVESWEEP_PLOT_SCRIPT="$work/slow_plot.sh" \
    "$drivesweep" run "$study" --jobs 2 --out out --quiet >stdout.txt 2>stderr.txt &
  local pid=$!
  local waited=0
  while [[ ! -s started ]] && ((waited < 400)) && kill -0 "$pid" 2>/dev/null; do
    sleep 0.05
    waited=$((waited + 1))
  done
  [[ -s started ]] || fail "the plot script did not start within 20 s: $(cat stderr.txt)"
  local script_pid
  script_pid=$(cat started)
  signal_expecting_130 "$pid" INT "SIGINT while plotting"
  grep -q "^interrupted: while drawing the plots" stderr.txt ||
    fail "stderr does not say \"interrupted: while drawing the plots\": $(cat stderr.txt)"
  grep -q "^warning" stderr.txt && fail "stderr warns besides: $(cat stderr.txt)"
  if kill -0 "$script_pid" 2>/dev/null; then
    kill -s KILL "$script_pid"
    fail "the plot script (pid $script_pid) was still running"
  fi
  for f in results.json results.csv report.md pareto.csv plot-data.json; do
    [[ -f out/$f ]] || fail "out/$f was not written"
  done
  grep -q '"interrupted": false' out/results.json 2>/dev/null ||
    fail "out/results.json lacks \"interrupted\": false (the sweep itself was complete)"
  grep -q "not drawn\*\*: interrupted" out/report.md 2>/dev/null ||
    fail "out/report.md does not say the plots were interrupted"
  local extra
  extra=$(cd out && ls -A | grep -v -x -e results.json -e results.csv -e report.md \
    -e pareto.csv -e plot-data.json -e .drivesweep-files)
  [[ -z $extra ]] || fail "out/ holds files an interrupted plotting leaves out: $extra"
  finish
}

# start_unprivileged_case DRIVESWEEP WORK: sets RUN_AS and enters a fresh WORK folder.
start_unprivileged_case() {
  choose_unprivileged_runner "$1"
  fresh_dir "$2"
  cd "$2" || exit 1
}

# make_unreadable FILE WORK: mode 000 for FILE (skips when that does not stop this user), and a
# WORK folder the unprivileged run may write in, should it (wrongly) get as far as writing.
make_unreadable() {
  chmod 000 "$1"
  if [[ ${#RUN_AS[@]} -eq 0 ]] && [[ -r $1 ]]; then
    skip "mode 000 does not stop this user from reading (CAP_DAC_OVERRIDE?)"
  fi
  chmod 777 "$2"
}

case_unreadable_study() {
  local drivesweep=$1 work=$2
  start_unprivileged_case "$drivesweep" "$work"
  printf '{"name": "unreadable", "objective": {"maximize": "top_speed_mph"}}\n' >unreadable.json
  make_unreadable unreadable.json "$work"
  run_captured "${RUN_AS[@]}" "$drivesweep" validate unreadable.json
  expect_error 2 "validate" "unreadable.json: cannot open: permission denied"
  run_captured "${RUN_AS[@]}" "$drivesweep" run unreadable.json --out out --quiet
  expect_error 2 "run" "unreadable.json: cannot open: permission denied"
  [[ ! -e out ]] || fail "run on an unreadable study created out/"
  run_captured "${RUN_AS[@]}" "$drivesweep" simulate unreadable.json --csv out.csv
  expect_error 2 "simulate" "unreadable.json: cannot open: permission denied"
  [[ ! -e out.csv ]] || fail "simulate on an unreadable design wrote out.csv"
  finish
}

case_unreadable_template() {
  local drivesweep=$1 template=$2 work=$3
  start_unprivileged_case "$drivesweep" "$work"
  cp "$template" unreadable.txt
  make_unreadable unreadable.txt "$work"
  run_captured "${RUN_AS[@]}" "$drivesweep" import unreadable.txt -o design.json
  expect_error 2 "import" "unreadable.txt: cannot open: permission denied"
  [[ ! -e design.json ]] || fail "import of an unreadable template wrote design.json"
  finish
}

case_unwritable_out() {
  local drivesweep=$1 study=$2 work=$3
  start_unprivileged_case "$drivesweep" "$work"
  cp "$study" study.json
  chmod 644 study.json
  mkdir locked
  chmod 555 locked
  if [[ ${#RUN_AS[@]} -eq 0 ]] && [[ -w locked ]]; then
    skip "mode 555 does not stop this user from writing (CAP_DAC_OVERRIDE?)"
  fi
  # An existing folder that cannot be written.
  run_captured "${RUN_AS[@]}" "$drivesweep" run study.json --no-prune --out locked --quiet
  expect_error 3 "--out locked" "locked: output folder is not writable: permission denied"
  ((ELAPSED_MS < 5000)) || fail "--out locked: the error came after $ELAPSED_MS ms, not before any work"
  # A folder to create where that is not allowed.
  run_captured "${RUN_AS[@]}" "$drivesweep" run study.json --no-prune --out locked/new --quiet
  expect_error 3 "--out locked/new" "locked/new: cannot create the output folder: "
  ((ELAPSED_MS < 5000)) || fail "--out locked/new: the error came after $ELAPSED_MS ms, not before any work"
  local left
  left=$(ls -A locked)
  [[ -z $left ]] || fail "locked/ is not empty: $left"
  chmod 755 locked
  finish
}

mode=${1:-}
shift || true
case $mode in
  signal) case_signal "$@" ;;
  signal_while_plotting) case_signal_while_plotting "$@" ;;
  unreadable_study) case_unreadable_study "$@" ;;
  unreadable_template) case_unreadable_template "$@" ;;
  unwritable_out) case_unwritable_out "$@" ;;
  *)
    echo "usage: $0 signal|signal_while_plotting|unreadable_study|unreadable_template|unwritable_out ARG..." >&2
    exit 2
    ;;
esac
