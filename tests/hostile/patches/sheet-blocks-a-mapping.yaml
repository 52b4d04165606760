# expect: 'blocks' must be a list
blocks:
  A1: {kind: summer, in: {+ref: 1}, out: s}
