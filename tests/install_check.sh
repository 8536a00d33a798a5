#!/usr/bin/env bash
# cmake --install into a temporary prefix, then the installed program on a shipped study:
#   install_check.sh CMAKE BUILD_DIR
# Checks that the program, plot.py, the schema, the studies, the man page and the bash completion
# are where a user looks for them, that the installed program runs an installed example with
# --plots and draws them with the installed plot.py (not the source tree's), and that the man
# page has every command's help and its examples, study format, environment (every DRIVESWEEP_
# variable src/ reads), files and exit status.
set -euo pipefail
cmake_command=$1 build_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "install_check: $*" >&2; exit 1; }

"$cmake_command" --install "$build_dir" --prefix "$prefix" >/dev/null
for f in bin/drivesweep share/drivesweep/plot.py share/drivesweep/study.schema.json \
         share/doc/drivesweep/examples/top-speed-under-traction.json \
         share/man/man1/drivesweep.1 share/bash-completion/completions/drivesweep; do
  [[ -f $prefix/$f ]] || fail "$prefix/$f was not installed"
done
[[ -x $prefix/bin/drivesweep ]] || fail "bin/drivesweep is not executable"
examples=$(find "$prefix/share/doc/drivesweep/examples" -name '*.json' | wc -l)
shipped=$(find "$(dirname "$0")/../studies" -name '*.json' | wc -l)
[[ $examples -eq $shipped ]] || fail "$examples examples installed, $shipped studies shipped"
"$prefix/bin/drivesweep" schema | cmp -s - "$prefix/share/drivesweep/study.schema.json" ||
  fail "the installed schema is not what the installed program prints"

# A python3 that notes which plot script it was given, then runs it.
cat > "$work/python" <<SCRIPT
#!/bin/sh
echo "\$1" >> "$work/scripts-run"
exec /usr/bin/python3 "\$@"
SCRIPT
chmod +x "$work/python"
(cd "$work" && DRIVESWEEP_PYTHON=$work/python "$prefix/bin/drivesweep" run --quiet --plots \
   --out out "$prefix/share/doc/drivesweep/examples/top-speed-under-traction.json" > run.txt) ||
  fail "the installed drivesweep run failed: $(cat "$work/run.txt")"
for f in results.csv results.json report.md; do
  [[ -s $work/out/$f ]] || fail "the installed run wrote no $f"
done
ls "$work"/out/*.png >/dev/null 2>&1 || fail "the installed run drew no plot"
used=$(sort -u "$work/scripts-run" | xargs -r realpath -m)
[[ $used == "$prefix/share/drivesweep/plot.py" ]] ||
  fail "plots drawn with $used, not the installed $prefix/share/drivesweep/plot.py"

page=$prefix/share/man/man1/drivesweep.1
grep -q '^\.TH DRIVESWEEP 1 ' "$page" || fail "$page has no .TH title line"
for command in simulate import init validate run list schema help version; do
  grep -q "^\.SS $command\$" "$page" || fail "the man page has no section for $command"
done
grep -q -- "--csv-plain" "$page" || fail "the man page does not show simulate --csv-plain"
for section in EXAMPLES "STUDY FORMAT" ENVIRONMENT FILES "EXIT STATUS"; do
  grep -q "^\.SH $section\$" "$page" || fail "the man page has no $section section"
done
grep -q "^drivesweep init my-robot\$" "$page" || fail "the man page's examples do not start with init"
for variable in DRIVESWEEP_PYTHON DRIVESWEEP_PLOT_SCRIPT; do
  grep -q "^\.B $variable\$" "$page" || fail "the man page's ENVIRONMENT does not name $variable"
done
# Every variable the program reads is named there.
for variable in $(grep -rhoE 'env\("DRIVESWEEP_[A-Z_]+"|getenv\("DRIVESWEEP_[A-Z_]+"' \
                    "$(dirname "$0")/../src" | grep -oE 'DRIVESWEEP_[A-Z_]+' | sort -u); do
  grep -q "^\.B $variable\$" "$page" || fail "the man page's ENVIRONMENT does not name $variable"
done
if command -v man >/dev/null; then  # the page renders without troff's warnings
  warnings=$(MANWIDTH=80 man --warnings -l "$page" 2>&1 >/dev/null | grep -iE 'warning|error' || true)
  [[ -z $warnings ]] || fail "man reports problems with the page: $warnings"
fi
echo "install_check: installed into $prefix and ran $prefix/bin/drivesweep"
