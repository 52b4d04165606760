# expect: division by zero at column 2
blocks:
  - {name: A1, kind: summer, in: {+ref: 1/0}, out: s}
