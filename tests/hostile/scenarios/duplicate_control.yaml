# expect: duplicate_control.yaml:6: YAML: duplicate key 'de'
scenario: twice
trim: {mach: 0.9, alt: 30000}
inputs:
  de: {step: {t: 1, v: 1}}
  de: {step: {t: 2, v: -1}}
