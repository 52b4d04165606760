# expect: needs parameter 'k'
blocks:
  - {name: P1, kind: pot, in: +ref, out: a}
