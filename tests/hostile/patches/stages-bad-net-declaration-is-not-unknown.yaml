# expect: net x: scale must not be zero
# not: unknown net 'x'
# not: open input
nets:
  x: {quantity: x, unit: m, scale: 0}
blocks:
  - {name: A1, kind: summer, in: {x: 1}, out: s}
