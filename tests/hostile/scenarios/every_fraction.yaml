# expect: every_fraction.yaml:4: every: a whole number ≥ 1 (record every n-th step), not 2.7
scenario: x
trim: {mach: 0.9, alt: 30000}
every: 2.7
