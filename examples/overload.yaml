sheet: overload
title: "A patch that overloads on purpose"
notes: |
  I1 integrates -20 V/s... its input is -20 V, so it climbs at 20 V/s and
  reaches the machine unit at t = 5 s; the input reverses at t = 8 s and the
  integrator comes straight off the limit (no wind-up): x = 100 - 20 (t - 8).
  A1 amplifies x by 3, so it overloads from t = 100/60 s = 1.667 s while
  3 x > 100, until x falls back below 33.3 V at t = 8 + 66.7/20 = 11.33 s.
nets:
  x:   {quantity: x, unit: V, scale: 1}
  u:   {quantity: input, unit: V, scale: 1}
  -3x: {quantity: x, unit: V, scale: -3}
blocks:
  - {name: U, kind: input, signal: {table: [[0, -20], [8, -20], [8, 20]]}, out: u}
  - {name: I1, kind: integrator, in: {u: 1}, out: x, ic: 0}
  - {name: A1, kind: summer, in: {x: 3}, out: -3x}
