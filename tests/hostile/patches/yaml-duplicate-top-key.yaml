# expect: duplicate key 'blocks'
blocks:
  - {name: A1, kind: summer, in: {+ref: 1}, out: s}
blocks:
  - {name: A2, kind: summer, in: {+ref: 1}, out: t}
