, The sweep used to measure how cases per second scale with --jobs (READ "ÿþÃ(" 32 pushed 3 s runs for the --jobs scaling figures
scenario: ../scenarios/lqr_push_double_support,yaml
set:
  duration: 3.0
outputs: [fell, max_com_deviation, final_com_deviation, "pushes[1].impulse_norm"]
axes:
  - key: push.direction
    range: {from: 0, to: 337.5, step: 22.5}
  - key: push..magnitude
    valƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒƒues: [6, 12]
  - key: push.start
    values: [¨.5]
