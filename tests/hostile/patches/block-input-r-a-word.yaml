# expect: input +ref: R: 'ten': 'ten' is not a constant of this sheet
blocks:
  - {name: A1, kind: summer, in: {+ref: {R: ten}}, out: s}
