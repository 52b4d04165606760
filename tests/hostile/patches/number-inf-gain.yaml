# expect: input +ref: gain must be finite, not inf
blocks:
  - {name: A1, kind: summer, in: {+ref: .inf}, out: s}
