# .nan taps were once accepted: NaN compares false, so they passed every test
# expect: C1: taps and values must be finite numbers (not .nan or .inf)
blocks:
  - {name: S1, kind: servo, in: {+ref: 0.1}, out: mach}
  - {name: C1, kind: card, taps: [0, .nan, 2], values: [0, 0.5, 1], exc: +ref, servo: S1, out: c}
