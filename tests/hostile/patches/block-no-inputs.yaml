# expect: A1: no inputs
blocks:
  - {name: A1, kind: summer, in: {}, out: s}
