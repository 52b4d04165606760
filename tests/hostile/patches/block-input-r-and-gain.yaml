# expect: input +ref: give one of R (MΩ) or gain
blocks:
  - {name: A1, kind: summer, in: {+ref: {R: 1, gain: 2}}, out: s}
