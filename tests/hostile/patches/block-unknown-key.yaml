# expect: summer has no 'rff' (did you mean 'rf'?)
blocks:
  - {name: A1, kind: summer, in: {+ref: 1}, rff: 2, out: s}
