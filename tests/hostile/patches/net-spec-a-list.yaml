# expect: net x: a net is {quantity, unit, scale}
nets:
  x: [x, m, 2]
blocks: []
