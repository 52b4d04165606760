# expect: C1: taps and values must be finite numbers (not .nan or .inf)
blocks:
  - {name: S1, kind: servo, in: {+ref: 0.1}, out: mach}
  - {name: C1, kind: card, taps: [0, 1], values: [0, .inf], exc: +ref, servo: S1, out: c}
