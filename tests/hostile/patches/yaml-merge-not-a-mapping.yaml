# expect: expected a mapping or list of mappings for merging
blocks:
  - {<<: 5, name: P1, kind: pot, in: +ref, k: 0.5, out: a}
