# expect: mach_quoted.yaml:3: trim: mach: a Mach number, not '0.9'
scenario: x
trim: {mach: '0.9', alt: 30000}
