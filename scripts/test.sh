#!/usr/bin/env bash
# Installs what is missing, builds Release into build/, and runs the whole test suite.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PUSHSIM_BUILD_DIR:-$root/build}
"$root/scripts/setup-build.sh"
cd "$build"
ctest --output-on-failure -j "$(nproc)" "$@"
