# expect: signal_infinite.yaml:5: inputs: da: pulse: every value must be a finite number
scenario: x
trim: {mach: 0.9, alt: 30000}
inputs:
  da: {pulse: {t: 1, width: 1, v: .inf}}
