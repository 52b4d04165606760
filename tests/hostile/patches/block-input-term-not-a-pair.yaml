# expect: an input term is [net, gain], not ['a']
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.5, out: a}
  - {name: A1, kind: summer, in: [[a]], out: s}
