#!/usr/bin/env bash
# Shared by run.sh and test.sh: install missing packages, configure Release into build/,
# and build. Environment: PUSHSIM_WERROR=ON turns warnings into errors (CI sets it),
# PUSHSIM_BUILD_DIR overrides build/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PUSHSIM_BUILD_DIR:-$root/build}

"$root/scripts/install-deps.sh"

mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DPUSHSIM_WERROR="${PUSHSIM_WERROR:-OFF}" >"$build/configure.log" 2>&1 || {
  cat "$build/configure.log" >&2
  echo "setup-build: cmake configure failed (log above)" >&2
  exit 1
}
# quiet progress lines; warnings and errors still show
if ! cmake --build "$build" -j "$(nproc)" 2>&1 |
    { grep -vE '^\[ *[0-9]+%\] (Building|Linking|Built)|^(Consolidate|Scanning)' || true; }; then
  echo "setup-build: build failed" >&2
  exit 1
fi
