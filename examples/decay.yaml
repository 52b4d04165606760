sheet: decay
title: "Exponential decay: x' = -x / 2 s, x(0) = 100 V"
notes: "Answer: x = 100 exp(-t/2)."
nets:
  x:  {quantity: x, unit: V, scale: 1}
  kx: {quantity: x/2, unit: V, scale: 1}
blocks:
  - {name: P1, kind: pot, in: x, k: 0.5, out: kx, source: "time constant 1/k = 2 s"}
  - {name: I1, kind: integrator, in: {kx: 1}, out: x, ic: 100}
