# expect: ic = 150 is outside [-100, 100]
blocks:
  - {name: I1, kind: integrator, in: {+ref: 1}, ic: 150, out: x}
