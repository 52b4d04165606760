# expect: a net's quantity and unit are text
nets:
  x: {quantity: [x, y], unit: m}
blocks: []
