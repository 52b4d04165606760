# expect: C1: card 99 is not in the card set
blocks:
  - {name: S1, kind: servo, in: {+ref: 0.1}, out: mach}
  - {name: C1, kind: card, card: 99, exc: +ref, servo: S1, out: c}
