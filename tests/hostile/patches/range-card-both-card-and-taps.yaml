# expect: give either card: N, or taps and values
blocks:
  - {name: S1, kind: servo, in: {+ref: 0.1}, out: mach}
  - {name: C1, kind: card, card: 2, taps: [0, 1], values: [0, 1], exc: +ref, servo: S1, out: c}
