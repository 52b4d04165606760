# expect: has a character that cannot be printed
blocks:
  - {name: "A1\e[2J", kind: summer, in: {+ref: 1}, out: s}
