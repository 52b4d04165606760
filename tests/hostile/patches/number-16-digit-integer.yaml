# expect: gain: an integer of 16 digits: more than the limit of 15 digits
blocks:
  - {name: A1, kind: summer, in: {+ref: 1234567890123456}, out: s}
