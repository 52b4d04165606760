# expect: k = 1.5 is outside [0, 1]
blocks:
  - {name: P1, kind: pot, in: +ref, k: 1.5, out: a}
