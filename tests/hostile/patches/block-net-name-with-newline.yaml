# expect: has a character that cannot be printed
# not-line: b
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.5, out: "a\nb"}
