# expect: an alias inside the node it names (a recursive structure)
blocks: &b
  - {name: A1, kind: summer, in: {+ref: 1}, out: s}
  - *b
