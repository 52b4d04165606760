# expect: cannot read 'half' as int
blocks:
  - {name: P1, kind: pot, in: +ref, k: !!int half, out: a}
