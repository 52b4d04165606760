# expect: unknown kind 'integrater' (did you mean 'integrator'?)
blocks:
  - {name: I1, kind: integrater, in: {+ref: 1}, out: x}
