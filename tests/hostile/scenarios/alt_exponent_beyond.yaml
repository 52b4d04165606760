# expect: alt_exponent_beyond.yaml:3: trim: alt: 1,000,000,000 ft is outside the cards' range
scenario: x
trim: {mach: 0.9, alt: 1e9}
