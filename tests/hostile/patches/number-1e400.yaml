# 1e400 is a number (YAML 1.2), too large for a double
# expect: ic must be finite, not inf
blocks:
  - {name: I1, kind: integrator, in: {+ref: 1}, ic: 1e400, out: x}
