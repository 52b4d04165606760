# expect: every_beyond_steps.yaml:5: every: 5000 is more than the run's 1,000 steps
scenario: x
trim: {mach: 0.9, alt: 30000}
t_end: 1
every: 5000
