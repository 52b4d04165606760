# expect: servo 'S9' is no block
blocks:
  - {name: C1, kind: card, taps: [0, 1], values: [0, 1], exc: +ref, servo: S9, out: c}
