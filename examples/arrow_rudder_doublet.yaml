scenario: "2 degree rudder doublet at M 0.9, 30,000 ft"
patch: ../patches/arrow
trim: {mach: 0.9, alt: 30000}
inputs:
  dr: {doublet: {t: 1.0, width: 1.0, v: 2.0}}     # deg
t_end: 30
record: [2b, p/4, r, phi/2, psi/2, 2a, 2q, -V/50, h/800]
