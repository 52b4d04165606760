# expect: unknown kind '7'
blocks:
  - {name: A1, kind: 7, in: {+ref: 1}, out: s}
