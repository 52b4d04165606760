# expect: a mapping key must be a plain scalar
nets:
  [a, b]: {quantity: two}
blocks: []
