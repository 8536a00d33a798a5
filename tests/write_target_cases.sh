#!/usr/bin/env bash
# Command-line checks of where drivesweep writes, on paths a cmake -P script cannot make (a FIFO,
# a device node, a symlink) or redirections it cannot do. Run by ctest
# (tests/write_target_cli_tests.cmake); exit 0 pass, 1 fail, 77 skipped (SKIP_RETURN_CODE).
#
#   write_target_cases.sh CASE DRIVESWEEP WORK_DIR [STUDY]
#     device        simulate --csv NULL: exit 0, NULL still a character device
#     fifo          simulate --csv FIFO with a reader: exit 0, the reader gets the CSV, FIFO stays
#     symlink       simulate --csv LINK: exit 0, LINK still a link, its target holds the CSV
#     full          simulate --csv FULL: exit 3, one line "...: cannot write: no space left..."
#     stdout_full   schema, list and simulate with stdout on /dev/full: exit 3, one line each
#     folder        simulate --csv DIR and import --out DIR: exit 2, one line, DIR untouched
#     dangling_out  run STUDY --out LINK, LINK a dangling symlink: exit 2, one line naming it
#     empty_out     run STUDY --out "": exit 2, one line, nothing written
#     folder_in_out run STUDY and fit (STUDY's folder's logs/shear-force-sprint.csv) with a folder
#                   where report.md / fit.md goes in --out: exit 2, one line, before any work
#                   (nothing on stdout: no ranked table, no fit summary)
#     stdout_file   simulate --csv /dev/stdout (and /dev/fd/1) with stdout redirected to a file:
#                   the file holds the whole CSV and then the whole console table, one after the
#                   other (neither written over the other)
#
# NULL and FULL are /dev/null and /dev/full when not root; as root (where a wrong rename would
# replace the system's node) they are nodes made in WORK_DIR with mknod (1, 3) and (1, 7).

set -u
source "$(dirname "${BASH_SOURCE[0]}")/support/case_report.sh"

# device_node NAME MINOR: prints the path of a character device (1, MINOR) that may be written.
device_node() {
  if [[ $(id -u) -ne 0 ]]; then
    echo "/dev/$1"
    return
  fi
  mknod "$PWD/$1" c 1 "$2" 2>/dev/null || exit "$SKIP"
  echo "$PWD/$1"
}

# Runs "$@"; sets EXIT, OUT and ERR.
run_captured() {
  "$@" >stdout.txt 2>stderr.txt
  EXIT=$?
  OUT=$(cat stdout.txt)
  ERR=$(cat stderr.txt)
  rm -f stdout.txt stderr.txt
}

# expect_one_error WHAT CODE FRAGMENT: exit CODE and stderr exactly one "error: " line with it.
expect_one_error() {
  local what=$1 code=$2 fragment=$3
  [[ $EXIT -eq $code ]] || fail "$what: exit code $EXIT, expected $code (stderr: $ERR)"
  [[ $(printf '%s\n' "$ERR" | wc -l) -eq 1 ]] || fail "$what: stderr is not one line: $ERR"
  [[ $ERR == "error: "*"$fragment"* ]] || fail "$what: stderr lacks \"error: ...$fragment\": $ERR"
}

is_calculator_csv() { grep -q '^Time(s),Speed(mph),Accel(g),Force(N),Torque(Nm),Status' "$1"; }

readonly case_name=$1 drivesweep=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1

case $case_name in
  device)
    null=$(device_node null 3) || exit "$SKIP"
    run_captured "$drivesweep" simulate --csv "$null"
    [[ $EXIT -eq 0 ]] || fail "simulate --csv $null: exit code $EXIT (stderr: $ERR)"
    [[ -c $null ]] || fail "$null is no longer a character device"
    ;;
  fifo)
    mkfifo pipe
    timeout 20 cat pipe >received.csv &
    reader=$!
    run_captured timeout 20 "$drivesweep" simulate --csv pipe
    [[ $EXIT -eq 0 ]] || fail "simulate --csv pipe: exit code $EXIT (stderr: $ERR)"
    wait "$reader" || fail "the FIFO's reader did not get an end of file (exit $?)"
    [[ -p pipe ]] || fail "pipe is no longer a FIFO"
    is_calculator_csv received.csv || fail "the reader did not get the calculator's CSV"
    ;;
  symlink)
    mkdir elsewhere
    echo "old" >elsewhere/real.csv
    ln -s elsewhere/real.csv link.csv
    run_captured "$drivesweep" simulate --csv link.csv
    [[ $EXIT -eq 0 ]] || fail "simulate --csv link.csv: exit code $EXIT (stderr: $ERR)"
    [[ -L link.csv ]] || fail "link.csv is no longer a symlink"
    [[ $(readlink link.csv) == elsewhere/real.csv ]] || fail "link.csv points elsewhere now"
    is_calculator_csv elsewhere/real.csv || fail "the link's target does not hold the CSV"
    ;;
  stdout_file)
    for name in /dev/stdout /dev/fd/1; do
      "$drivesweep" simulate --csv "$name" >out.txt 2>stderr.txt
      EXIT=$?
      [[ $EXIT -eq 0 ]] || fail "simulate --csv $name >out.txt: exit code $EXIT ($(cat stderr.txt))"
      [[ $(head -n 1 out.txt) == "--- CONFIGURATION SPECS ---" ]] ||
        fail "simulate --csv $name >out.txt: the file does not start with the CSV's header"
      is_calculator_csv out.txt || fail "simulate --csv $name >out.txt: no CSV rows' header"
      [[ $(grep -c '^time s  speed mph' out.txt) -eq 1 ]] ||
        fail "simulate --csv $name >out.txt: the console table is not there once"
      csv_rows=$(grep -cE '^[0-9.]+,[-0-9.e]+,' out.txt)
      [[ $csv_rows -eq 251 ]] || fail "simulate --csv $name >out.txt: $csv_rows CSV rows, not 251"
    done
    ;;
  full)
    full=$(device_node full 7) || exit "$SKIP"
    run_captured "$drivesweep" simulate --csv "$full"
    expect_one_error "simulate --csv $full" 3 "$full: cannot write: no space left on device"
    [[ -c $full ]] || fail "$full is no longer a character device"
    ;;
  stdout_full)
    [[ -w /dev/full ]] || exit "$SKIP"
    for command in "schema" "list parameters" "simulate" "simulate --json" "--help"; do
      # shellcheck disable=SC2086 # the command's words
      "$drivesweep" $command >/dev/full 2>stderr.txt
      EXIT=$?
      ERR=$(cat stderr.txt)
      expect_one_error "$command >/dev/full" 3 "standard output: cannot write: no space left on device"
    done
    ;;
  folder)
    mkdir a-folder
    run_captured "$drivesweep" simulate --csv a-folder
    expect_one_error "simulate --csv a-folder" 2 "a-folder: is a folder, not a file"
    [[ -z $OUT ]] || fail "simulate --csv a-folder printed: $OUT"
    run_captured "$drivesweep" import "$4" --out a-folder
    expect_one_error "import --out a-folder" 2 "a-folder: is a folder, not a file"
    [[ -z $(ls -A a-folder) ]] || fail "a-folder is not empty: $(ls -A a-folder)"
    ;;
  folder_in_out)
    mkdir -p out/report.md fit-out/fit.md
    run_captured "$drivesweep" run "$4" --out out --quiet
    expect_one_error "run --out out (report.md a folder)" 2 "out/report.md: is a folder, not a file"
    [[ -z $OUT ]] || fail "run --out out (report.md a folder) worked first, printing: $OUT"
    run_captured "$drivesweep" fit "$(dirname "$4")/logs/shear-force-sprint.csv" --design "$4" \
      --out fit-out --no-plots
    expect_one_error "fit --out fit-out (fit.md a folder)" 2 "fit-out/fit.md: is a folder, not a file"
    [[ -z $OUT ]] || fail "fit --out fit-out (fit.md a folder) fitted first, printing: $OUT"
    ;;
  dangling_out)
    ln -s missing-folder out
    run_captured "$drivesweep" run "$4" --out out --quiet
    expect_one_error "run --out out (dangling)" 2 \
      "out: a symlink to \"missing-folder\", which does not exist"
    [[ -L out && ! -e missing-folder ]] || fail "the dangling link or its target changed"
    ;;
  empty_out)
    run_captured "$drivesweep" run "$4" --out "" --quiet
    expect_one_error "run --out \"\"" 2 '--out "": an empty folder name; give --out a folder'
    [[ -z $(ls -A) ]] || fail "run --out \"\" wrote: $(ls -A)"
    ;;
  *)
    echo "unknown case $case_name" >&2
    exit 2
    ;;
esac
finish
