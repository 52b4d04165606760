# expect: trim_needs_alt.yaml:3: trim: needs alt
scenario: x
trim: {mach: 0.9}
