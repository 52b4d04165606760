# expect: input +ref: gain must be a number, not [1, 2]
blocks:
  - {name: A1, kind: summer, in: {+ref: [1, 2]}, out: s}
