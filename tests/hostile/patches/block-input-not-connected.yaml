# expect: input 'in' is not connected
blocks:
  - {name: P1, kind: pot, k: 0.5, out: a}
