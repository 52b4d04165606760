# an explicit key overrides a merged one, but the same key written twice is still a duplicate
# expect: duplicate key 'k'
base: &pot {kind: pot, in: +ref}
blocks:
  - {<<: *pot, name: P1, k: 0.5, k: 0.25, out: a}
