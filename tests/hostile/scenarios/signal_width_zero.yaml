# expect: signal_width_zero.yaml:5: inputs: da: doublet: width must be positive
scenario: x
trim: {mach: 0.9, alt: 30000}
inputs:
  da: {doublet: {t: 1, width: 0, v: 2}}
