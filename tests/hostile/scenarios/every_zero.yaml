# expect: every_zero.yaml:4: every: a whole number ≥ 1 (record every n-th step), not 0
scenario: x
trim: {mach: 0.9, alt: 30000}
every: 0
