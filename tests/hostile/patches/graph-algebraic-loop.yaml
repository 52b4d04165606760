# expect: algebraic loop with no integrator and no high-gain amplifier: A1 -> A2 -> A1
blocks:
  - {name: A1, kind: summer, in: {t: 1}, out: s}
  - {name: A2, kind: summer, in: {s: 1}, out: t}
