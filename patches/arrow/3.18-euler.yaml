sheet: "3.18"
title: "Euler angle resolution (pitch only so far)"
notes: |
  theta' = q (wings level).  A servo follows 2 theta and turns a sine/cosine
  resolver (reconstructed: the report's Euler resolution circuit is lost) that
  gives 100 sin theta and 100 cos theta for the drag, lift and altitude sheets.
nets:
  2th:      {quantity: theta, unit: deg, scale: 2}
  th_shaft: {quantity: theta, unit: deg, scale: 2}
  100cos:   {quantity: cos theta, unit: "1", scale: 100}
  100sin:   {quantity: sin theta, unit: "1", scale: 100}
blocks:
  - {name: I_TH, kind: integrator, in: {-2q: 1}, out: 2th, ic: 0, source: "theta' = q"}
  - {name: TH, kind: servo, in: {2th: 1}, out: th_shaft, source: "reconstructed: theta servo"}
  - {name: RES_TH, kind: resolver, servo: TH, x: +ref, cos: 100cos, sin: 100sin, deg_per_volt: 0.5,
     source: "reconstructed: resolver on the theta shaft (2 V per degree)"}
