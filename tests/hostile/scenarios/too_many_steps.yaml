# expect: too_many_steps.yaml:4: t_end: 1e+06 s at dt = 1e-12 s is 1e+18 steps, more than the 9.01e+15 a run can count
scenario: x
trim: {mach: 0.9, alt: 30000}
t_end: 1e6
dt: 1e-12
every: 100000000000000
