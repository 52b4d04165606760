# expect: signal_exponent_overflow.yaml:5: inputs: de: step: every value must be a finite number
scenario: x
trim: {mach: 0.9, alt: 30000}
inputs:
  de: {step: {t: 1, v: 1e999}}
