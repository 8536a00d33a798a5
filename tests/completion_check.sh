#!/usr/bin/env bash
# The bash completion as bash runs it: sources the completion, sets COMP_WORDS, COMP_CWORD,
# COMP_LINE and COMP_POINT for a command line as typed, calls the function `complete` registered
# for drivesweep, and checks COMPREPLY.
#   completion_check.sh COMPLETION_FILE DRIVESWEEP
set -uo pipefail
completion=$1 drivesweep=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# shellcheck source=/dev/null
source "$completion" || { echo "completion_check: cannot source $completion" >&2; exit 1; }
function=$(complete -p drivesweep 2>/dev/null | sed -n 's/.* -F \([^ ]*\) .*/\1/p')
if [[ -z $function ]]; then
  echo "completion_check: $completion registers no function for drivesweep" >&2
  exit 1
fi

# complete_line LINE: COMPREPLY for LINE with the cursor at its end. The words are split as bash
# splits them: at blanks, and around "=" (in COMP_WORDBREAKS); a trailing blank starts a new word.
complete_line() {
  local line=$1
  read -ra COMP_WORDS <<< "${line//=/ = }"
  [[ $line == *" " ]] && COMP_WORDS+=("")
  COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
  COMP_LINE=$line
  COMP_POINT=${#line}
  COMPREPLY=()
  "$function" drivesweep "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD - 1]}"
}

fail() {
  echo "completion_check: '$1': $2; COMPREPLY is (${COMPREPLY[*]})" >&2
  failures=$((failures + 1))
}

# expect LINE WORD...: COMPREPLY for LINE holds every WORD.
expect() {
  local line=$1 word
  shift
  complete_line "$line"
  for word in "$@"; do
    [[ " ${COMPREPLY[*]} " == *" $word "* ]] || fail "$line" "no $word"
  done
}

# expect_only LINE WORD...: COMPREPLY for LINE is exactly the WORDs, in that order.
expect_only() {
  local line=$1
  shift
  complete_line "$line"
  [[ "${COMPREPLY[*]}" == "$*" ]] || fail "$line" "expected exactly ($*)"
}

# reject LINE WORD...: COMPREPLY for LINE holds none of the WORDs.
reject() {
  local line=$1 word
  shift
  complete_line "$line"
  for word in "$@"; do
    [[ " ${COMPREPLY[*]} " != *" $word "* ]] || fail "$line" "$word offered"
  done
}

# Commands.
expect_only "drivesweep sim" simulate
expect "drivesweep " simulate import validate run fit list schema help version
expect_only "drivesweep --v" --version
expect_only "drivesweep help fi" fit
# Each command's own options, after the program's own options too.
expect "drivesweep run --" --jobs --out --top --quiet --no-prune --plots --max-designs
reject "drivesweep run --" --set --json --free
expect_only "drivesweep --version run --qu" --quiet
expect "drivesweep simulate --" --set --method --csv --csv-plain --json --distance-ft
expect_only "drivesweep fit --fr" --free
# Parameter names where one is expected: --set NAME=, fit's --free NAME,...; none for a value.
expect_only "drivesweep simulate --set front_w" front_wheel_diameter_in=
expect_only "drivesweep simulate --dt 0.01 --set rear_pulley_t" rear_pulley_teeth=
expect_only "drivesweep simulate --set front_wheel_diameter_in=" 
expect_only "drivesweep simulate --set front_wheel_diameter_in=2" 
expect_only "drivesweep fit --free speed_f" speed_factor
expect_only "drivesweep fit --free friction_coefficient,drivetrain_e" \
  friction_coefficient,drivetrain_efficiency
reject "drivesweep simulate --set top_sp" top_speed_mph=
# list: what to list, then the names of that kind.
expect_only "drivesweep list m" metrics
expect_only "drivesweep list metrics time_to" time_to_distance_s
expect "drivesweep list metrics traction_ratio t" top_speed_mph traction_limited_time_s
reject "drivesweep list metrics front_w" front_wheel_diameter_in
expect_only "drivesweep list parameters front_wheel_d" front_wheel_diameter_in
# Files for a study, a design or an option's path, after options and their values.
mkdir -p "$work/studies" && touch "$work/studies/my-study.json" "$work/mine.csv"
cd "$work" || exit 1
expect_only "drivesweep run --jobs 2 studies/my" studies/my-study.json
expect_only "drivesweep simulate --csv mi" mine.csv
expect_only "drivesweep run --out=stu" studies

# Every name `list` prints is offered, and nothing else (the names read here from its table).
names() { "$drivesweep" list "$1" | sed -n '/^---/,$p' | sed '1d' | awk '{print $1}'; }
for what in parameters metrics; do
  mapfile -t listed < <(names "$what")
  ((${#listed[@]} > 0)) || fail "list $what" "drivesweep list $what printed no names"
  expect_only "drivesweep list $what " "${listed[@]}"
done
# Every command `drivesweep --help` lists is offered.
mapfile -t commands < <("$drivesweep" --help | sed -n '/^Subcommands:/,/^$/p' |
                        awk '/^  [a-z]/ {print $1}')
expect_only "drivesweep " "${commands[@]}"

if ((failures > 0)); then
  echo "completion_check: $failures failed" >&2
  exit 1
fi
echo "completion_check: every case passed"
