# expect: alt_negative.yaml:4: trim: alt: -1,000 ft is outside the cards' range: altitude 0 to 80,000 ft
scenario: x
trim:
  alt: -1000
  mach: 0.9
