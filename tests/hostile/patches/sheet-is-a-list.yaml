# expect: a sheet is a mapping with 'nets' and 'blocks'
- {name: A1, kind: summer, in: {+ref: 1}, out: s}
