# expect: t_end_text.yaml:4: t_end: a positive number of seconds, not '30 s'
scenario: x
trim: {mach: 0.9, alt: 30000}
t_end: 30 s
