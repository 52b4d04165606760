# problems: 6
# expect: many_problems.yaml:9: trim: mach: a Mach number, not true
# expect: many_problems.yaml:9: trim: alt: -1,000 ft is outside
# expect: many_problems.yaml:10: ics: V: the airspeed must be > 0
# expect: many_problems.yaml:11: t_end: a positive number of seconds, not true
# expect: many_problems.yaml:12: every: a whole number ≥ 1
# expect: many_problems.yaml:13: unknown key 'tend'
scenario: x
trim: {mach: true, alt: -1000}
ics: {V: 0}
t_end: true
every: 2.7
tend: 3
