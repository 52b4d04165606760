# expect: YAML: while parsing a quoted scalar: found unknown escape character
blocks:
  - {name: A1, kind: summer, in: {+ref: 1}, out: s, source: "C:\qux"}
