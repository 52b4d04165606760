# expect: C1: card 11 is blank in the card set
blocks:
  - {name: S1, kind: servo, in: {+ref: 0.1}, out: mach}
  - {name: C1, kind: card, card: 11, exc: +ref, servo: S1, out: c}
