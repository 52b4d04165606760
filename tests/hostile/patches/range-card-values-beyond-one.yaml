# expect: a card's tap fractions must lie within ±1
blocks:
  - {name: S1, kind: servo, in: {+ref: 0.1}, out: mach}
  - {name: C1, kind: card, taps: [0, 1], values: [0, 1.5], exc: +ref, servo: S1, out: c}
