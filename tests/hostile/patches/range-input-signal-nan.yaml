# expect: step: every value must be a finite number
blocks:
  - {name: U1, kind: input, signal: {step: {t: .nan, v: 10}}, out: u}
