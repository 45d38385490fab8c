# The sweep used to measure how cases per second scale with --jobs (README "Sweeps"): 32
# plain runs of 3 s, LQR-momentum in double support pushed on the torso from 16 directions
# with 6 and 12 N s.
#   build/bin/pushsim sweep sweeps/scaling.yaml --out /tmp/scaling_j1 --jobs 1
description: 32 pushed 3 s runs for the --jobs scaling figures
scenario: ../scenarios/lqr_push_double_support.yaml
set:
  duration: 3.0
outputs: [fell, max_com_deviation, final_com_deviation, "pushes[0].impulse_norm"]
axes:
  - key: push.direction
    range: {from: 0, to: 337.5, step: 1e-300}
  - key: push.magnitude
    values: [6, 12]
  - key: push.start
    values: [0.5]
