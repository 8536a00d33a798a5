#!/usr/bin/env bash
# The Debian package as a user gets it: cpack -G DEB from the build tree into a temporary folder,
# then dpkg -x into a temporary root, and the unpacked program on shipped examples:
#   package_check.sh CPACK BUILD_DIR SOURCE_DIR
# Checks the file name (drivesweep_VERSION_ARCH.deb), the control fields, that Depends names
# exactly the libraries dpkg-shlibdeps finds in the program plus python3, python3-matplotlib and
# libjs-chart.js, that every file a user looks for is in it, and that the unpacked drivesweep
# prints its version, runs an example study (its plots drawn by the unpacked plot.py, its
# report.html with the installed Chart.js), reads one that uses the unpacked parts file and
# imports the example template, and that the unpacked bash completion completes.
set -euo pipefail
cpack_command=$1 build_dir=$2 source_dir=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "package_check: $*" >&2; exit 1; }

"$cpack_command" -G DEB --config "$build_dir/CPackConfig.cmake" -B "$work/pkg" \
  >"$work/cpack.txt" 2>&1 || fail "cpack failed: $(cat "$work/cpack.txt")"
version=$("$build_dir/drivesweep" --version | sed -n "1s/^drivesweep //p")
deb=$work/pkg/drivesweep_${version}_$(dpkg --print-architecture).deb
[[ -f $deb ]] || fail "no $(basename "$deb"); cpack made: $(ls "$work/pkg")"

field() { dpkg-deb -f "$deb" "$1"; }
[[ $(field Package) == drivesweep ]] || fail "Package: $(field Package)"
[[ $(field Version) == "$version" ]] || fail "Version: $(field Version), not $version"
[[ $(field Maintainer) == *"<"*"@"*">" ]] || fail "Maintainer: '$(field Maintainer)' has no address"
[[ $(field Description) == *drivetrain* ]] || fail "Description: '$(field Description)'"

root=$work/root
dpkg -x "$deb" "$root"
bin=$root/usr/bin/drivesweep
share=$root/usr/share
examples=$share/doc/drivesweep/examples
for f in "$bin" "$share/man/man1/drivesweep.1" "$share/bash-completion/completions/drivesweep" \
         "$share/drivesweep/plot.py" "$share/drivesweep/study.schema.json" \
         "$examples/top-speed-under-traction.json" "$examples/logs/shear-force-sprint.csv" \
         "$examples/DrivetrainInputTemplate.txt" \
         "$share/doc/drivesweep/parts/shear-force.json"; do
  [[ -f $f ]] || fail "${f#"$root"/} is not in the package"
done
[[ -x $bin && -x $share/drivesweep/plot.py ]] || fail "usr/bin/drivesweep or plot.py cannot be run"
packed=$(find "$examples" -maxdepth 1 -name '*.json' | wc -l)
shipped=$(find "$source_dir/studies" -maxdepth 1 -name '*.json' | wc -l)
[[ $packed -eq $shipped ]] || fail "$packed examples packed, $shipped studies shipped"

# Depends: the packages of the libraries the program links (dpkg-shlibdeps, which reads a
# debian/control from its working folder), then what the plots and report.html need; the same
# set, any order.
mkdir -p "$work/shlibdeps/debian"
touch "$work/shlibdeps/debian/control"
found=$(cd "$work/shlibdeps" && dpkg-shlibdeps -O -e "$bin" 2>/dev/null |
  sed -n 's/^shlibs:Depends=//p')
[[ -n $found ]] || fail "dpkg-shlibdeps found no libraries in usr/bin/drivesweep"
items() { tr ',' '\n' | sed 's/^ *//; s/ *$//' | sort; }
wanted=$(printf '%s, python3, python3-matplotlib, libjs-chart.js' "$found" | items)
declared=$(field Depends | items)
[[ $declared == "$wanted" ]] || fail "Depends: $(field Depends); dpkg-shlibdeps, the plots" \
  "and report.html need: $(echo "$wanted" | paste -sd, | sed 's/,/, /g')" \
  "(set them in cmake/package.cmake)"

[[ $("$bin" --version | head -n 1) == "drivesweep $version" ]] ||
  fail "usr/bin/drivesweep --version printed $("$bin" --version)"
# A python3 that notes which plot script it was given, then runs it.
cat > "$work/python" <<SCRIPT
#!/bin/sh
echo "\$1" >> "$work/scripts-run"
exec /usr/bin/python3 "\$@"
SCRIPT
chmod +x "$work/python"
mkdir "$work/run"
(cd "$work/run" && DRIVESWEEP_PYTHON=$work/python "$bin" run --quiet --plots --html --out out \
   "$examples/top-speed-under-traction.json" > run.txt 2>&1) ||
  fail "the unpacked drivesweep run failed: $(cat "$work/run/run.txt")"
for f in results.csv results.json report.md report.html; do
  [[ -s $work/run/out/$f ]] || fail "the unpacked run wrote no $f"
done
ls "$work"/run/out/*.png >/dev/null 2>&1 || fail "the unpacked run drew no plot"
used=$(sort -u "$work/scripts-run" | xargs -r realpath -m)
[[ $used == "$share/drivesweep/plot.py" ]] ||
  fail "plots drawn with $used, not the unpacked $share/drivesweep/plot.py"
# An example that reads ../parts/shear-force.json from beside the examples, and the template.
"$bin" validate "$examples/buildable-sweep.json" > "$work/validate.txt" 2>&1 ||
  fail "the unpacked drivesweep cannot read buildable-sweep.json: $(cat "$work/validate.txt")"
"$bin" import "$examples/DrivetrainInputTemplate.txt" > "$work/design.json" 2>&1 ||
  fail "the unpacked drivesweep cannot import the example template: $(cat "$work/design.json")"

"$source_dir/tests/completion_check.sh" "$share/bash-completion/completions/drivesweep" "$bin" \
  >/dev/null || fail "the unpacked bash completion fails tests/completion_check.sh"
echo "package_check: $(basename "$deb") unpacked into $root ran $(field Package) $version"
