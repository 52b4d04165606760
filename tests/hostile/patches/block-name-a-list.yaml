# expect: a block's name is one name, not ['A', 1]
blocks:
  - {name: [A, 1], kind: summer, in: {+ref: 1}, out: s}
