# expect: block has no name
blocks:
  - {kind: summer, in: {+ref: 1}, out: s}
