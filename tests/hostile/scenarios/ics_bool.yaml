# expect: ics_bool.yaml:4: ics: phi: a number of deg, not true
scenario: x
trim: {mach: 0.9, alt: 30000}
ics: {phi: on}
