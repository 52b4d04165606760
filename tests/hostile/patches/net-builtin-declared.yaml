# expect: net +ref: is a built-in net (the reference or ground)
nets:
  +ref: {quantity: reference}
blocks: []
