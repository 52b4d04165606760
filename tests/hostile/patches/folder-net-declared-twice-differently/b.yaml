nets:
  x: {quantity: x, unit: ft, scale: 2}
blocks: []
