# docs/mpc.md's full sweep (issue 14): the largest chest impulse at nine times around the
# double support after the fourth step of a walk in place (8 steps, thesis timing, no wall), in
# the eight directions of the ground plane, fixed footsteps (planner preview) against the
# footstep MPC, both on the whole-body ID-QP. The double support runs over [5.8, 5.9) s; the
# times are -0.4 .. +0.4 s from its start. 144 bisections.
#   build/bin/pushsim sweep sweeps/mpc_8_directions.yaml --out out/mpc_8_directions --jobs 2
#   build/bin/pushsim sweep-plot out/mpc_8_directions/results.csv --out out/mpc_8_directions \
#     --group controller.planner --versus push_start
description: Largest impulse over 8 directions and 9 gait times, fixed footsteps vs footstep MPC
scenario: ../scenarios/walk_in_place.yaml
kind: max_impulse
set:
  duration: 12.3                 # the walk's end (11.3 s) and a second
  gait.steps: 8
  world.wall.position: [0.0, 5.0, 1.0]  # the wall 4.95 m away: nothing but the feet holds the robot
  controller.stabilizer: id_qp
push:
  link: chest
  point: [0.0, 0.0, 0.2]         # chest centre line, 0.2 m above the waist [m]
  direction: [1.0, 0.0, 0.0]     # replaced by the direction axis
  start: 5.8                     # replaced by the start axis [s]
  duration: 0.1                  # [s]
search:
  max_impulse: 50                # [N s]
  tolerance: 1.0                 # [N s]
  scan: 4                        # first-round impulses
  settle: 2.0                    # [s] after the walk
axes:
  - key: controller.planner
    values: [preview, mpc]
  - key: push.start              # [s]
    values: [5.4, 5.5, 5.6, 5.7, 5.8, 5.9, 6.0, 6.1, 6.2]
  - key: push.direction          # [deg] from +x (forward) towards +y (left)
    range: {from: 0, to: 315, step: 45}
