# expect: A1: block has no kind
blocks:
  - {name: A1, in: {+ref: 1}, out: s}
