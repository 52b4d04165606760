# stage: flight
# expect: ics_speed_beyond_cards.yaml:5: ics: V: the start, V = 4000 ft/s at 30,000 ft, is M 4.02: outside the cards' 0 < M ≤ 2.5
scenario: x
trim: {mach: 0.9, alt: 30000}
ics: {V: 4000}
