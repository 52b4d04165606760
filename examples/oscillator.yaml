sheet: oscillator
title: "Sine/cosine generator: x'' = -w^2 x, w = 2 rad/s, x(0) = 80 V"
notes: |
  The classic dynamic check of a pair of integrators and an inverter.
  Answer: x = 80 cos 2t, y = 80 sin 2t.
nets:
  x:  {quantity: x, unit: V, scale: 1}
  -x: {quantity: x, unit: V, scale: -1}
  -y: {quantity: y, unit: V, scale: -1}
blocks:
  - {name: I1, kind: integrator, in: {x: {R: 0.5}}, out: -y, ic: 0, source: "-y' = -2x"}
  - {name: I2, kind: integrator, in: {-y: {R: 0.5}}, out: -x, ic: -80, source: "-x' = 2y"}
  - {name: A1, kind: summer, in: {-x: 1}, out: x, source: inverter}
