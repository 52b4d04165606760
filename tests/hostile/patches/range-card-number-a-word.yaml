# expect: card must be a card number, not 'seven'
blocks:
  - {name: S1, kind: servo, in: {+ref: 0.1}, out: mach}
  - {name: C1, kind: card, card: seven, exc: +ref, servo: S1, out: c}
