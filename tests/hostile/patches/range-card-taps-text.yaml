# expect: taps and values must be lists of numbers
blocks:
  - {name: S1, kind: servo, in: {+ref: 0.1}, out: mach}
  - {name: C1, kind: card, taps: [0, one], values: [0, 1], exc: +ref, servo: S1, out: c}
