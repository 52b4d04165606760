# expect: dt_null.yaml:4: dt: a positive number of seconds, not nothing
scenario: x
trim: {mach: 0.9, alt: 30000}
dt:
