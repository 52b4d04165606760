# expect: YAML: while scanning a quoted scalar: found unexpected end of stream
blocks:
  - {name: A1, kind: summer, in: {+ref: 1}, out: s, source: "not closed}
