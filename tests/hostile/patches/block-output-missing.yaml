# expect: output 'out' names no net
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.5}
