# A soak (issue 18): one hour of simulated time standing under seeded random pushes, headless,
# without a log (at 1 kHz an hour of log.csv is gigabytes). Run it as a command, not a test:
#   /usr/bin/time -v build/bin/pushsim run scenarios/soak_random_pushes.yaml --out out/soak
# and read the largest RSS from time and the falls and drift from summary.json.
description: One hour standing under random pushes of 2-6 N s from any horizontal direction
robot:
  urdf: ../assets/humanoid/humanoid.urdf
  posture: stand
world:
  wall: {enabled: false}
duration: 3600.0
seed: 11
random_pushes:
  force: [20, 60]               # [N] for 0.1 s: 2-6 N s
  duration: 0.1
  interval: [2.0, 4.0]
  start: 1.0
  links: [chest, pelvis]
controller:
  type: lqr_momentum
output:
  log: false
