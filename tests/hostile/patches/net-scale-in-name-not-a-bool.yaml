# expect: scale_in_name is true or false, not 'maybe'
nets:
  2q: {quantity: q, unit: deg/s, scale_in_name: maybe}
blocks: []
