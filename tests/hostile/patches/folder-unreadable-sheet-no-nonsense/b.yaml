blocks:
  - {name: A2, kind: summer, in: {s: 1}, out: t}
  - {name: P1, kind: pot, in: t, k: 2, out: u}
