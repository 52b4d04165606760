# expect: mach_beyond_cards.yaml:3: trim: mach: M 3 is outside the trim's range 0 < M ≤ 2.5: the cards' tables end at M 2.5
scenario: x
trim: {mach: 3, alt: 30000}
