# expect: k must be finite, not nan
blocks:
  - {name: P1, kind: pot, in: +ref, k: .nan, out: a}
