# expect: unknown net key 'scael' (did you mean 'scale'?)
nets:
  x: {quantity: x, unit: m, scael: 2}
blocks: []
