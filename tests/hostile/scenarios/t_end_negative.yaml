# expect: t_end_negative.yaml:4: t_end: must be > 0, not -5
scenario: x
trim: {mach: 0.9, alt: 30000}
t_end: -5
