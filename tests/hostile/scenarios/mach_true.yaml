# expect: mach_true.yaml:3: trim: mach: a Mach number, not true
scenario: x
trim: {mach: true, alt: 30000}
