# expect: declared differently at
nets:
  x: {quantity: x, unit: m, scale: 2}
blocks:
  - {name: A1, kind: summer, in: {+ref: 1}, out: x}
