# shellcheck shell=bash
# Shared by the command-line case scripts (tests/*_cases.sh, tests/fit_*_case.sh): a case
# collects its failures with `fail MESSAGE` and ends with `finish` (exit 0 "passed", or exit 1
# with one "FAILED: ..." line per failure); exit SKIP (77, ctest's SKIP_RETURN_CODE) skips it.
# `densify_log LOG FACTOR`: LOG (a time_ms,speed_mph sprint) sampled FACTOR times as densely, by
# straight lines between its rows, on stdout. Source it; do not run it.

readonly SKIP=77
failures=()
fail() { failures+=("$*"); }
finish() {
  if ((${#failures[@]} > 0)); then
    printf 'FAILED: %s\n' "${failures[@]}" >&2
    exit 1
  fi
  echo "passed"
  exit 0
}

densify_log() {
  awk -F, -v factor="$2" 'NR == 1 { print "time_ms,speed_mph"; next }
    $2 != "" {
      if (have) for (k = 0; k < factor; ++k) {
        printf "%.4f,%.5f\n", t + (k / factor) * ($1 - t), v + (k / factor) * ($2 - v)
      }
      t = $1; v = $2; have = 1
    }' "$1"
}
