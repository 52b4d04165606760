# expect: reads 'x', which nothing drives (open input)
nets:
  x: {quantity: x, unit: m}
blocks:
  - {name: A1, kind: summer, in: {x: 1}, out: s}
