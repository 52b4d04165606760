# expect: a block is a mapping with name and kind
blocks:
  - A1
