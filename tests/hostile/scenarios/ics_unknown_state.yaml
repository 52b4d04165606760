# expect: ics_unknown_state.yaml:5: ics: unknown state 'thetta'
# expect: did you mean 'theta'?
scenario: x
trim: {mach: 0.9, alt: 30000}
ics: {thetta: 3}
