scenario: "2 degree aileron pulse (1 s) at M 0.9, 30,000 ft"
patch: ../patches/arrow
trim: {mach: 0.9, alt: 30000}
inputs:
  da: {pulse: {t: 1.0, width: 1.0, v: 2.0}}       # deg
t_end: 30
record: [p/4, phi/2, 2b, r, psi/2, 2a, 2q, 2th, h/800]
