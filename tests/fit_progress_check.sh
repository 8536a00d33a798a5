#!/usr/bin/env bash
# `drivesweep fit` on a terminal (a pseudo-terminal from script(1)) shows one progress line on
# stderr, redrawn in place: the optimiser's starts done of all with a percentage, and the
# evaluations so far. Its files are the same bytes as a fit with stderr not a terminal, which
# shows nothing.
#   fit_progress_check.sh DRIVESWEEP LOG DESIGN WORK_DIR
# The log is LOG (the shipped sprint, time_ms and speed_mph) sampled 100 times as densely, by
# straight lines between its rows: a fit of a few seconds, long enough for the line to show.
set -u
source "$(dirname "${BASH_SOURCE[0]}")/support/case_report.sh"
drivesweep=$1 log=$2 design=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0
check() { if ! eval "$1"; then echo "FAILED: $2"; fail=1; fi; }
densify_log "$log" 100 >dense.csv

script -qfec "stty cols 100; '$drivesweep' fit dense.csv --design '$design' --no-plots --out tty" \
  typescript >/dev/null 2>&1
check '[ -f tty/fit.json ]' "the fit on a terminal wrote no fit.json"
tr '\n' '\r' <typescript | tr '\r' '\n' | grep -aE '^(\[|[0-9.]+ %).* starts' >lines || true
check '[ -s lines ]' "no progress line on the terminal"
check 'grep -aqE "^\[[= ]{20}\] [0-9]+\.[0-9] %  [0-9] of 8 starts .*[0-9,]+ evaluations" lines' \
  "no line with the bar, the percentage, the starts and the evaluations"
check '! awk "length(\$0) > 99 { found = 1 } END { exit !found }" lines' "a line wider than 99 columns"

"$drivesweep" fit dense.csv --design "$design" --no-plots --out plain >stdout 2>stderr
check '! grep -q "starts" stderr' "a progress line when stderr is not a terminal"
for f in fit.json fit.md fitted-design.json; do
  check "cmp -s tty/$f plain/$f" "$f differs between the terminal run and the plain one"
done
[ $fail = 0 ] && echo "progress line and files checked"
exit $fail
