sheet: bang_bang
title: "Relay bang-bang: x'' = -10 sign(x) V/s^2, x(0) = 50 V"
notes: |
  The relay connects +100 V while x <= 0 and -100 V while x > 0.
  Answer: a symmetric oscillation of amplitude 50 V, period
  4 sqrt(2 * 50 / 10) = 12.649 s, peak velocity sqrt(2 * 10 * 50) = 31.62 V/s.
nets:
  x:  {quantity: x, unit: V, scale: 1}
  -v: {quantity: velocity, unit: V/s, scale: -1}
  u:  {quantity: relay output, unit: V, scale: 1}
blocks:
  - {name: R1, kind: relay, ctl: x, a: +ref, b: -ref, out: u}
  - {name: I1, kind: integrator, in: {u: 0.1}, out: -v, ic: 0}
  - {name: I2, kind: integrator, in: {-v: 1}, out: x, ic: 50}
