# expect: d = -2 is outside [0, inf]
blocks:
  - {name: D1, kind: deadzone, in: +ref, d: -2, out: z}
