# expect: scale must be finite, not -inf
nets:
  x: {quantity: x, unit: m, scale: -.inf}
blocks:
  - {name: A1, kind: summer, in: {+ref: 1}, out: x}
