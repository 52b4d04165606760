# expect: mach_infinite.yaml:3: trim: mach: a Mach number, not inf: it must be finite
scenario: x
trim: {mach: .inf, alt: 30000}
