#!/usr/bin/env bash
# Every shipped study under each batch kernel this CPU runs (DRIVESWEEP_LANES), compared with the
# baseline kernel's results byte for byte:
#   lanes_same_results_check.sh DRIVESWEEP STUDIES_DIR
# results.csv and results.json must be identical; a kernel the CPU cannot run must be refused
# (exit 2, one line naming the kernels it runs), and then is not compared.
set -euo pipefail
bin=$1 studies=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "lanes_same_results_check: $*" >&2; exit 1; }

kernels=()
for kernel in baseline avx2 avx512; do
  if DRIVESWEEP_LANES=$kernel "$bin" --version >"$work/version.txt" 2>"$work/error.txt"; then
    grep -qx "lanes: $kernel (DRIVESWEEP_LANES; this CPU has .*$kernel.*)" "$work/version.txt" ||
      fail "DRIVESWEEP_LANES=$kernel: --version printed $(cat "$work/version.txt")"
    kernels+=("$kernel")
  else
    status=$?
    [[ $status -eq 2 && $(wc -l <"$work/error.txt") -eq 1 ]] &&
      grep -q "^error: DRIVESWEEP_LANES=$kernel: this CPU cannot run it; the kernels this CPU runs are baseline" \
        "$work/error.txt" || fail "DRIVESWEEP_LANES=$kernel: exit $status, $(cat "$work/error.txt")"
  fi
done
[[ ${kernels[0]} == baseline ]] || fail "the baseline kernel does not run"

studies_run=0
for study in "$studies"/*.json; do
  stem=$(basename "$study" .json)
  for kernel in "${kernels[@]}"; do
    out=$work/$kernel/$stem
    mkdir -p "$work/$kernel"
    DRIVESWEEP_LANES=$kernel "$bin" run "$study" --quiet --jobs 2 --out "$out" >/dev/null ||
      fail "DRIVESWEEP_LANES=$kernel drivesweep run $stem.json: exit $?"
    [[ $kernel == baseline ]] && continue
    for file in results.csv results.json; do
      cmp -s "$work/baseline/$stem/$file" "$out/$file" ||
        fail "$stem.json: $file under $kernel differs from the baseline kernel's:
$(diff "$work/baseline/$stem/$file" "$out/$file" | head -n 20)"
    done
  done
  studies_run=$((studies_run + 1))
done
[[ $studies_run -gt 0 ]] || fail "no study in $studies"
echo "lanes_same_results_check: $studies_run studies alike under ${kernels[*]}"
