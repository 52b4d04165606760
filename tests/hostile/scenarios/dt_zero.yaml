# expect: dt_zero.yaml:4: dt: must be > 0, not 0
scenario: x
trim: {mach: 0.9, alt: 30000}
dt: 0
