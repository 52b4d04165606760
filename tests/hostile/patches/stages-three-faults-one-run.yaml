# a loader problem, a graph problem and a compiler problem, once three runs of check
# expect: P1: k = 1.5 is outside [0, 1]
# expect: A1: input in reads unknown net 'nope'
# expect: C1: card 99 is not in the card set
# not: unknown net 'a'
# not: 'a', which nothing drives
blocks:
  - {name: P1, kind: pot, in: +ref, k: 1.5, out: a}
  - {name: A1, kind: summer, in: {a: 1, nope: 1}, out: b}
  - {name: S1, kind: servo, in: {+ref: 0.1}, out: mach}
  - {name: C1, kind: card, card: 99, exc: b, servo: S1, out: c}
