# expect: hysteresis = -1 is outside [0, inf]
blocks:
  - {name: R1, kind: relay, ctl: +ref, a: +ref, b: -ref, hysteresis: -1, out: r}
