# expect: input +ref: gain must be a number, not None
blocks:
  - {name: A1, kind: summer, in: {+ref: ~}, out: s}
