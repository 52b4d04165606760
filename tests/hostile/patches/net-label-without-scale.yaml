# expect: scale_in_name: false, but the name gives no scale
nets:
  x: {quantity: x, unit: m, scale_in_name: false}
blocks: []
