# expect: servo 'P1' is a pot, not a servo
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.5, out: a}
  - {name: C1, kind: card, taps: [0, 1], values: [0, 1], exc: +ref, servo: P1, out: c}
