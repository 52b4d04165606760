# expect: S1: the shaft stops are inverted: lo = 50 V is above hi = 10 V
blocks:
  - {name: S1, kind: servo, in: {+ref: 0.1}, lo: 50, hi: 10, out: mach}
