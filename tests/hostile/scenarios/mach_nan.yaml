# expect: mach_nan.yaml:3: trim: mach: a Mach number, not nan: it must be finite
scenario: x
trim: {mach: .nan, alt: 30000}
