# expect: could not determine a constructor for the tag '!pot'
blocks:
  - !pot {name: P1, in: +ref, k: 0.5, out: a}
