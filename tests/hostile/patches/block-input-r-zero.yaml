# expect: input +ref: R = 0 MΩ must be positive
blocks:
  - {name: A1, kind: summer, in: {+ref: {R: 0}}, out: s}
