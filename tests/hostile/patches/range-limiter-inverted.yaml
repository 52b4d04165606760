# an inverted limiter was once accepted, and clamped to hi
# expect: L1: the limits are inverted: lo = 5 V is above hi = -5 V
blocks:
  - {name: L1, kind: limiter, in: +ref, lo: 5, hi: -5, out: x}
