# expect: taps must increase
blocks:
  - {name: S1, kind: servo, in: {+ref: 0.1}, out: mach}
  - {name: C1, kind: card, taps: [0, 2, 1], values: [0, 0.5, 1], exc: +ref, servo: S1, out: c}
