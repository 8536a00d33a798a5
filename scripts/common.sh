# Shared by scripts/run, scripts/test, scripts/bench, scripts/package, ...: install what is
# missing from Debian's packages, then configure and build. Source it; do not run it.

set -euo pipefail

DRIVESWEEP_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
DRIVESWEEP_PACKAGES=(cmake ninja-build g++ libnlopt-cxx-dev nlohmann-json3-dev libcli11-dev
                     libgtest-dev libgmock-dev libbenchmark-dev
                     python3-matplotlib   # scripts/plot.py: the plots of `drivesweep run`
                     python3-jsonschema   # tests/check_schema.py: the study schema's test
                     libjs-chart.js       # Chart.js, inlined in `drivesweep run --html`'s page
                     chromium python3-websocket python3-pil  # tests/check_report_html.py
                     dpkg-dev)            # dpkg-shlibdeps: the package's Depends, checked

# Installs the Debian packages that are not installed yet (apt-get update first).
ensure_packages() {
  local missing=()
  for pkg in "${DRIVESWEEP_PACKAGES[@]}" "$@"; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$pkg")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "drivesweep: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
}

# build_tree DIR BUILD_TYPE [extra cmake args...]: configures (once) and builds.
build_tree() {
  local dir="$1" type="$2"
  shift 2
  cmake -S "$DRIVESWEEP_ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE="$type" "$@" >/dev/null
  cmake --build "$dir" -- -j"$(nproc)" | grep -vE '^\[[0-9]+/[0-9]+\] ' || true
  test "${PIPESTATUS[0]}" -eq 0
}
