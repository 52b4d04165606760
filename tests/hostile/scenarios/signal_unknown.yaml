# expect: signal_unknown.yaml:5: inputs: de: unknown signal 'stpe' (did you mean 'step'?)
scenario: x
trim: {mach: 0.9, alt: 30000}
inputs:
  de: {stpe: {t: 1, v: 1}}
