# expect: ics_below_sea_level.yaml:4: ics: h: -500 ft is outside the cards' range: altitude 0 to 80,000 ft
scenario: x
trim: {mach: 0.9, alt: 30000}
ics: {h: -500}
