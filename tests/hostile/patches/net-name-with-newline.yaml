# expect: has a character that cannot be printed
# not-line: y
nets:
  "x\ny": {quantity: x}
blocks: []
