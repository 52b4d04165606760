# expect: YAML:
scenario: broken
trim: {mach: 0.9, alt: 30000}
inputs: {de: {step: {t: 1, v: 1}}
t_end: 5
