# expect: alt_beyond_cards.yaml:3: trim: alt: 90,000 ft is outside the cards' range: altitude 0 to 80,000 ft
scenario: x
trim: {mach: 0.9, alt: 90000}
