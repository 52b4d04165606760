# expect: S1: zeta = -1 is outside [0, inf]
# not: 'S1' is no block
# not: unknown net 'mach'
blocks:
  - {name: S1, kind: servo, in: {+ref: 0.1}, zeta: -1, out: mach}
  - {name: C1, kind: card, card: 2, exc: +ref, servo: S1, out: c}
