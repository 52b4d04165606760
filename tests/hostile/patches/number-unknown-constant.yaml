# expect: 'K_CN' is not a constant of this sheet (did you mean 'K_CM'?)
constants: {K_CM: 505/57.3}
blocks:
  - {name: A1, kind: summer, in: {+ref: {R: 4.4/K_CN}}, out: s}
