# expect: duplicate key 'in'
blocks:
  - {name: A1, kind: summer, in: {+ref: 1}, in: {-ref: 1}, out: s}
