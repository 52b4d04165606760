# expect: a card must be on a servo shaft (servo: NAME)
blocks:
  - {name: C1, kind: card, taps: [0, 1], values: [0, 1], exc: +ref, out: c}
