# expect: cannot read 'x' as float
blocks:
  - {name: P1, kind: pot, in: +ref, k: !!float x, out: a}
