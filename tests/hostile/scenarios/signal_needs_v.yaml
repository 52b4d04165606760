# expect: signal_needs_v.yaml:5: inputs: dr: step needs 'v' (it takes t, v, v0)
scenario: x
trim: {mach: 0.9, alt: 30000}
inputs:
  dr: {step: {t: 1}}
