# expect: net 's' is driven twice (A1.out, A2.out)
blocks:
  - {name: A1, kind: summer, in: {+ref: 1}, out: s}
  - {name: A2, kind: summer, in: {-ref: 1}, out: s}
