# expect: found undefined alias 'pot'
blocks:
  - {<<: *pot, name: P1, k: 0.5, out: a}
