sheet: "3.10"
title: "M^2 p/p0 servo utilisation"
notes: |
  Dynamic pressure is 0.7 P0 (M^2 P/P0).  Card 93 (P/P0, altitude servo)
  excited by -8M^2 gives -8M^2 P/P0; the M^2P/P0 servo follows 40 M^2 P/P0
  (scale reconstructed: 1.0 at 40 V leaves room for M 1.5 at sea level), and
  its ganged pots multiply lift, drag and pitching moment by it.
nets:
  c93:       {quantity: M^2 P/P0, unit: "1", scale: -8}
  8M2P:      {quantity: M^2 P/P0, unit: "1", scale: 8}
  mpp_shaft: {quantity: M^2 P/P0, unit: "1", scale: 40}
blocks:
  - {name: C93, kind: card, card: 93, servo: ALT, exc: -8M2, out: c93, source: "card 93: P/P0 excited by -8M^2"}
  - {name: A_MPP, kind: summer, in: {c93: {R: 1.0}}, out: 8M2P, source: "card 93 load resistor 1.0"}
  - {name: MPP, kind: servo, in: {8M2P: 5}, out: mpp_shaft, source: "sheet 3.10 (reconstructed scale 40 V per unit)"}
