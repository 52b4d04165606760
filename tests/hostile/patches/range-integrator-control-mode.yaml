# expect: control_mode must be HOLD or IC, not 'OP'
blocks:
  - {name: I1, kind: integrator, in: {+ref: 1}, control: +ref, control_mode: OP, out: x}
