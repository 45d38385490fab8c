#!/usr/bin/env bash
# Installs what is missing, builds Release into build/, and runs the whole test suite; then the
# sanitizer stage (scripts/sanitize.sh: ASan + UBSan over the unit tests, TSan over the threaded
# parts), unless ctest arguments are given or PUSHSIM_SANITIZE_STAGE=0.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PUSHSIM_BUILD_DIR:-$root/build}
"$root/scripts/setup-build.sh"
start=$(date +%s)
(cd "$build" && ctest --output-on-failure -j "$(nproc)" "$@")
echo "test.sh: the suite passed in $(($(date +%s) - start)) s"
if [ $# -eq 0 ] && [ "${PUSHSIM_SANITIZE_STAGE:-1}" != 0 ]; then
  "$root/scripts/sanitize.sh"
fi
