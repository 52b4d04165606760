# expect: inputs_unknown_control.yaml:5: inputs: unknown control 'elevator' (controls: de, da, dr, pla)
scenario: x
trim: {mach: 0.9, alt: 30000}
inputs:
  elevator: {step: {t: 1, v: 1}}
