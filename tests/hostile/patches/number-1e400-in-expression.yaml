# expect: '1e400' is too large for a double
blocks:
  - {name: I1, kind: integrator, in: {+ref: 1}, ic: "1e400", out: x}
