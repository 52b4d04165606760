# expect: t_end_true.yaml:4: t_end: a positive number of seconds, not true
scenario: x
trim: {mach: 0.9, alt: 30000}
t_end: true
