# stage: flight
# expect: power_lever_beyond_afterburner.yaml:7: inputs: pla: the power lever would reach
# expect: its travel is +0 to +2 (the lever: 0 idle, 1 military, 2 full afterburner
scenario: x
trim: {mach: 0.9, alt: 30000}
inputs:
  pla: {step: {t: 1, v: 2}}
