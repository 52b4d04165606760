scenario: "Released from 3 degrees of sideslip and 10 degrees of bank at M 1.5, 40,000 ft"
patch: ../patches/arrow
trim: {mach: 1.5, alt: 40000}
ics: {beta: 3.0, phi: 10.0}       # on top of the trim: the Dutch roll and the spiral, hands off
t_end: 30
record: [2b, p/4, r, phi/2, psi/2, 2a, 2q, 2th, h/800]
