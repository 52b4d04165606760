# expect: output out drives '+ref', a built-in net
blocks:
  - {name: A1, kind: summer, in: {-ref: 1}, out: +ref}
