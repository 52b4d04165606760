# expect: output 'out' takes one net name
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.5, out: [a, b]}
