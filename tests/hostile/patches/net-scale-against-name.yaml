# expect: net 2q: the name gives 2 V per unit but scale: is 3
nets:
  2q: {quantity: q, unit: deg/s, scale: 3}
blocks: []
