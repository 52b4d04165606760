# expect: unknown sheet key 'block' (did you mean 'blocks'?)
block:
  - {name: A1, kind: summer, in: {+ref: 1}, out: s}
