scenario: "1 degree elevator doublet at M 0.9, 30,000 ft"
patch: ../patches/arrow
trim: {mach: 0.9, alt: 30000}
inputs:
  de: {doublet: {t: 1.0, width: 1.0, v: 1.0}}     # deg, about the trim setting
t_end: 30
record: [2a, 2q, 2th, -V/50, h/800, 10nz, 2de]
