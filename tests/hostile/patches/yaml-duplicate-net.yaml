# expect: duplicate key 'x'
nets:
  x: {quantity: x, unit: V}
  x: {quantity: x, unit: m}
blocks:
  - {name: A1, kind: summer, in: {+ref: 1}, out: x}
