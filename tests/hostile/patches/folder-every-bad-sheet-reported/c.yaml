blocks:
  - {name: P1, kind: pot, in: +ref, k: -1, out: u}
