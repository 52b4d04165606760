# expect: mach_yes.yaml:3: trim: mach: a Mach number, not true
scenario: x
trim: {mach: yes, alt: 30000}
