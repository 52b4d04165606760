# expect: block name used twice (also at
blocks:
  - {name: A1, kind: summer, in: {+ref: 1}, out: s}
  - {name: A1, kind: summer, in: {-ref: 1}, out: t}
