# stage: flight
# expect: power_lever_below_idle.yaml:6: inputs: pla: the power lever would reach -
scenario: x
trim: {mach: 0.9, alt: 30000}
inputs:
  pla: {ramp: {t0: 1, t1: 2, v1: -1}}
