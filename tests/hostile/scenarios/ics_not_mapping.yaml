# expect: ics_not_mapping.yaml:4: ics: a mapping of state: value (V, alpha, beta, p, q, r, phi, theta, psi, h), not a list
scenario: x
trim: {mach: 0.9, alt: 30000}
ics: [3, 10]
