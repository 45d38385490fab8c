# The capture region in double support: the largest torso impulse recovered from each of 16
# directions in the ground plane, LQR-momentum against the diagonal PD (thesis ch. 3).
# Each case is the maxpush bisection of whole simulations of lqr_push_double_support.yaml
# (posture stand_centered, no wall), its pushes replaced by the one below.
#   build/bin/pushsim sweep sweeps/capture_region.yaml --out out/capture_region --jobs 2
#   build/bin/pushsim sweep-plot out/capture_region/results.csv --out out/capture_region \
#     --group controller.type --polar push.direction
description: Largest recovered torso impulse per direction, LQR-momentum vs diagonal PD
scenario: ../scenarios/lqr_push_double_support.yaml
kind: max_impulse
push:
  link: chest
  point: [0.0, 0.0, 0.2]         # chest centre line, 0.2 m above the waist [m]
  direction: [1.0, 0.0, 0.0]     # replaced by the direction axis
  start: 1.0                     # [s]
  duration: 0.1                  # [s]
search:
  max_impulse: 40                # [N s]
  tolerance: 0.5                 # [N s]
  settle: 3.0                    # [s] after the push
axes:
  - key: controller.type
    values: [lqr_momentum, pd_diag]
  - key: push.direction          # [deg] from +x (forward) towards +y (left)
    range: {from: 0, to: 337.5, step: 22.5}
