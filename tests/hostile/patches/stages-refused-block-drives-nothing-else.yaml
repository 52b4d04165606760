# the net a refused block drives is not also reported as unknown where it is read
# expect: X1: unknown kind 'sumer' (did you mean 'summer'?)
# not: unknown net 'e'
# not: A2:
blocks:
  - {name: X1, kind: sumer, in: {+ref: 1}, out: e}
  - {name: A2, kind: summer, in: {e: 1}, out: f}
