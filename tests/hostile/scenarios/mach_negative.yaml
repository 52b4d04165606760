# expect: mach_negative.yaml:3: trim: mach: M -0.9 is outside the trim's range 0 < M ≤ 2.5
scenario: x
trim: {mach: -0.9, alt: 30000}
