#!/usr/bin/env bash
# Installs what is missing, builds the two programs pushsim and pushsim-gui (Release, into
# build/) and runs a scenario headless; scripts/test.sh builds the tests and benchmarks too.
#   scripts/run.sh [SCENARIO] [-- extra pushsim run arguments]
# SCENARIO defaults to scenarios/wall_recovery_0step.yaml (walking beside the wall, pushed
# towards it, caught with the left hand); outputs go to out/<scenario name>/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PUSHSIM_BUILD_DIR:-$root/build}

scenario=$root/scenarios/wall_recovery_0step.yaml
if [ $# -gt 0 ] && [ "$1" != "--" ]; then
  scenario=$1
  shift
fi
[ $# -gt 0 ] && [ "$1" = "--" ] && shift
[ -f "$scenario" ] || { echo "run.sh: no scenario file '$scenario'" >&2; exit 2; }

"$root/scripts/setup-build.sh" pushsim pushsim-gui

name=$(basename "$scenario" .yaml)
out=$root/out/$name
"$build/bin/pushsim" run "$scenario" --out "$out" --video "$out/video.mp4" "$@"
echo "run.sh: outputs in $out"
