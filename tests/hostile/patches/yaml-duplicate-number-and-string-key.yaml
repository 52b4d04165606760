# a key is the text it is written as: 1 and '1' are the same key
# expect: duplicate key '1'
nets:
  1: {quantity: one}
  "1": {quantity: another one}
blocks: []
