# expect: digits after the point at column 1: more than 20 (the limit)
blocks:
  - {name: P1, kind: pot, in: +ref, k: "0.333333333333333333333333333333", out: a}
