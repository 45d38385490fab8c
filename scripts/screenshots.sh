#!/usr/bin/env bash
# Regenerates the images in screenshots/ from the shipped scenarios (headless, through EGL).
# The GUI screenshot (screenshots/gui.png) comes from the GUI smoke test instead.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PUSHSIM_BUILD_DIR:-$root/build}
"$root/scripts/setup-build.sh"
pushsim=$build/bin/pushsim
out=$root/screenshots
mkdir -p "$out"

shot() {  # scenario time file [extra options]
  local scenario=$1 at=$2 file=$3
  shift 3
  "$pushsim" screenshot "$root/scenarios/$scenario.yaml" --at "$at" --out "$out/$file" "$@"
}

shot wall_push 0.0 wall_push_start.png
shot wall_push 1.05 wall_push_during_push.png
shot recorded_push 1.03 recorded_push.png --camera side
shot stand 2.0 stand_front.png --camera front
shot lqr_push_sideways 1.45 sideways_one_foot.png --camera front
shot walk_in_place 4.1 walk_in_place.png
shot walk_forward 8.3 walk_forward.png --camera follow
shot walk_push_step 8.3 walk_push_step.png --camera side
# the MPC walk's video for the README (12 s, side camera)
"$pushsim" run "$root/scenarios/walk_push_step.yaml" --out "$(mktemp -d)" -q \
  --video "$out/walk_push_step.mp4" --camera side --width 960 --height 540
