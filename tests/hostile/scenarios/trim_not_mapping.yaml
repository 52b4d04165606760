# expect: trim_not_mapping.yaml:3: trim: {mach: M, alt: FT}, not 0.9
scenario: x
trim: 0.9
