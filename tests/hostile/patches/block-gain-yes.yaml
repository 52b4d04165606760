# expect: input +ref: gain must be a number, not True
blocks:
  - {name: A1, kind: summer, in: {+ref: yes}, out: s}
