#!/usr/bin/env bash
# An NLopt search run on a terminal (a pseudo-terminal from script(1)) shows one progress line
# on stderr, redrawn in place: the evaluations spent of the budget with a percentage, and the
# best feasible objective so far. Its result files are the same bytes as a run with stderr not
# a terminal, which shows nothing.
#   search_progress_check.sh DRIVESWEEP STUDY WORK_DIR
set -u
drivesweep=$1 study=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0
check() { if ! eval "$1"; then echo "FAILED: $2"; fail=1; fi; }

# 100 columns: the line must fit them.
script -qfec "stty cols 100; '$drivesweep' run '$study' --out tty" typescript >/dev/null 2>&1
check '[ -f tty/results.json ]' "the run on a terminal wrote no results.json"
# The redrawn lines: what follows each carriage return, up to the next one or a newline.
tr '\n' '\r' <typescript | tr '\r' '\n' | grep -aE '^(\[|[0-9.]+ %).* evaluations' >lines || true
check '[ -s lines ]' "no progress line on the terminal"
check 'grep -aqE "^\[[= ]{20}\] [0-9]+\.[0-9] %  [0-9,]+ of 3,000 evaluations  (best time_to_distance_s [0-9.]+|no feasible design yet)" lines' \
  "no line with the bar, the percentage, the evaluations of the budget and the best so far"
check 'grep -aq "best time_to_distance_s" lines' "the best feasible objective never shown"
check '! awk "length(\$0) > 99 { found = 1 } END { exit !found }" lines' "a line wider than 99 columns"

"$drivesweep" run "$study" --out plain >stdout 2>stderr
check '! grep -q "evaluations  " stderr' "a progress line when stderr is not a terminal"
for f in results.json results.csv report.md; do
  check "cmp -s tty/$f plain/$f" "$f differs between the terminal run and the plain one"
done
[ $fail = 0 ] && echo "progress line and results checked"
exit $fail
