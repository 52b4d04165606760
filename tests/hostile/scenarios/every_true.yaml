# expect: every_true.yaml:4: every: a whole number ≥ 1 (record every n-th step), not true
scenario: x
trim: {mach: 0.9, alt: 30000}
every: true
