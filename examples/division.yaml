sheet: division
title: "Division by a high-gain loop: z = -100 x / y"
notes: |
  The high-gain amplifier drives z until x + y z / 100 = 0 at its input.
  x is 15 V from a pot; y ramps from 20 V to 100 V over 8 s.
  Answer: z = -1500 / y (-75 V at the start, -15 V at the end).
nets:
  x: {quantity: numerator, unit: V, scale: 1}
  y: {quantity: denominator, unit: V, scale: 1}
  z: {quantity: quotient -100x/y, unit: V, scale: 1}
  yz: {quantity: y z / 100, unit: V, scale: 1}
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.15, out: x}
  - {name: Y, kind: input, signal: {ramp: {t0: 0, t1: 8, v0: 20, v1: 100}}, out: y}
  - {name: M1, kind: multiplier, x: y, y: z, out: yz}
  - {name: HG1, kind: highgain, in: {x: 1, yz: 1}, out: z, source: "division loop"}
