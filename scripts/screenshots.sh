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
shot walk_push_step 1.0 contact_reach.png
shot wall_push_hand 7.8 wall_push_hand.png
shot wall_recovery_0step 7.35 hand_catch.png
shot jvrc1_stand 2.0 jvrc1_stand_front.png --camera front
shot jvrc1_lqr_push 1.05 jvrc1_lqr_push.png
shot jvrc1_walk 5.2 jvrc1_walk_front.png --camera front
# the MPC walk's video for the README (12 s, side camera)
"$pushsim" run "$root/scenarios/walk_push_step.yaml" --out "$(mktemp -d)" -q \
  --video "$out/walk_push_step.mp4" --camera side --width 960 --height 540
# the hand catching the wall: the default demo of scripts/run.sh (11 s)
"$pushsim" run "$root/scenarios/wall_recovery_0step.yaml" --out "$(mktemp -d)" -q \
  --video "$out/wall_recovery_0step.mp4" --width 960 --height 540
# the GUI on the MPC walk, 0.45 s after the push: the MPC's slack among the plots (Xvfb)
gui_script=$(mktemp)
printf '0.0 move 700 700\n7.6 speed 0.1\n7.85 screenshot %s\n7.9 quit\n' "$out/gui_mpc.png" >"$gui_script"
xvfb-run -a -s "-screen 0 1280x720x24" "$(dirname "$pushsim")/pushsim-gui" \
  "$root/scenarios/walk_push_step.yaml" --script "$gui_script" --width 1280 --height 720
# the GUI on the default demo with the palm on the wall: the hand's decisions in the Gait window
printf '0.0 move 700 700\n7.2 speed 0.1\n7.5 screenshot %s\n7.55 quit\n' "$out/gui_hand.png" >"$gui_script"
xvfb-run -a -s "-screen 0 1280x720x24" "$(dirname "$pushsim")/pushsim-gui" \
  "$root/scenarios/wall_recovery_0step.yaml" --script "$gui_script" --width 1280 --height 720
rm -f "$gui_script"
