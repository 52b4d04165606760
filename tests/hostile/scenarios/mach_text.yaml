# expect: mach_text.yaml:3: trim: mach: a Mach number, not 'fast'
scenario: x
trim: {mach: fast, alt: 30000}
