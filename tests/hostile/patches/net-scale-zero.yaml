# expect: net x: scale must not be zero
nets:
  x: {quantity: x, unit: m, scale: 0}
blocks: []
