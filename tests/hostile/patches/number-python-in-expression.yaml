# expect: unexpected "'" at column 12
blocks:
  - {name: P1, kind: pot, in: +ref, k: "__import__('os').system('true')", out: a}
