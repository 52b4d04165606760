# expect: t_end_not_whole_steps.yaml:4: t_end: 1 s is not a whole number of steps of 0.3 s
scenario: x
trim: {mach: 0.9, alt: 30000}
t_end: 1
dt: 0.3
