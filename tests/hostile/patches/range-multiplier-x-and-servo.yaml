# expect: give exactly one of x (electronic) or servo (servo multiplier)
blocks:
  - {name: S1, kind: servo, in: {+ref: 0.1}, out: mach}
  - {name: M1, kind: multiplier, x: +ref, servo: S1, y: +ref, out: m}
