# expect: unknown signal 'stpe' (did you mean 'step'?)
blocks:
  - {name: U1, kind: input, signal: {stpe: {t: 1, v: 10}}, out: u}
