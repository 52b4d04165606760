sheet: "3.3"
title: "Sideslip equation: beta' and the side force"
notes: |
  beta' = alpha p/57.3 - r + (57.3/V)(g cos theta sin phi - V' beta/57.3 + Y/m)
  (sheet 1; the OCR's "alpha_D/57.3" is alpha p/57.3).
  CY = [CYbR + CYba alpha - (f20 + f21 alpha) g20] beta + CYdrR (1 - f19 g19) dr
  (sheet 1), cards 20, 63, 23, 24, 71 and 25, 26, 70, into Y/10,000.  The fin's
  elastic load (the E.T.L.) is formed once here, E = q S (f20 + f21 alpha) beta,
  times g20 (card 71), and taken off the side force and, on card 44's arm, off
  the yawing moment (sheet 3.6).  Cards 21 and 22 (the fin's own side force,
  "-YV/10,000") are not wired: sheet 1's equations do not use them.
  Load resistors are the card table's values set exactly (0.99791 for 1.0,
  2.00058 for 2.0, 4.98956 for 5.0 into Y/10,000): the printed scales are rounded.
  Where the table's input sign cannot give sheet 1's equation the block says so.
nets:
  2da:      {quantity: da, unit: deg, scale: 2}
  2b:       {quantity: beta, unit: deg, scale: 2}
  -2b:      {quantity: beta, unit: deg, scale: -2}
  -r:       {quantity: r, unit: deg/s, scale: -1}
  c20:      {quantity: card 20 wiper, unit: V, scale: 1}
  c63:      {quantity: card 63 wiper, unit: V, scale: 1}
  c23:      {quantity: card 23 wiper, unit: V, scale: 1}
  c24:      {quantity: card 24 wiper, unit: V, scale: 1}
  -E/4000:  {quantity: fin load before g20, unit: lb, scale: -0.00025}
  c71:      {quantity: card 71 wiper, unit: V, scale: 1}
  ETL/1000: {quantity: elastic tail load, unit: lb, scale: 0.001}
  c25:      {quantity: card 25 wiper, unit: V, scale: 1}
  c70:      {quantity: card 70 wiper, unit: V, scale: 1}
  2drg19MPP: {quantity: dr g19 M^2 P/P0, unit: deg, scale: 2}
  c26:      {quantity: card 26 wiper, unit: V, scale: 1}
  Y/10000:  {quantity: Y, unit: lb, scale: 0.0001}
  -Vdb/5:   {quantity: Vdot beta, unit: deg ft/s^2, scale: -0.2}
  -0.5By:   {quantity: By, unit: ft/s^2, scale: -0.5}
  Vzb:      {quantity: V (57.3 By/V) / 250, unit: V, scale: 1}
  2bdz:     {quantity: 57.3 By/V, unit: deg/s, scale: 2}
  ap/200:   {quantity: alpha p, unit: deg^2/s, scale: 0.005}
  -2bdot:   {quantity: betadot, unit: deg/s, scale: -2}
blocks:
  - {name: DA, kind: input, signal: {constant: 0}, out: 2da, source: "aileron, 2 V per degree"}
  - {name: I_B, kind: integrator, in: {-2bdot: 1}, out: 2b, ic: 0, source: "beta = integral of beta'"}
  - {name: A_MB, kind: summer, in: {2b: 1}, out: -2b, source: "reconstructed: inverter"}
  - {name: A_MR, kind: summer, in: {r: 1}, out: -r, source: "reconstructed: inverter"}
  # side force
  - {name: C20, kind: card, card: 20, servo: MACH, exc: 2bMPP, out: c20, source: "card 20: CYbetaR"}
  - {name: C63, kind: card, card: 63, servo: MACH, exc: 5abMPP/57.3, out: c63, source: "card 63: CYalphabeta"}
  - {name: C23, kind: card, card: 23, servo: MACH, exc: -2bMPP, out: c23, source: "card 23: f20"}
  - {name: C24, kind: card, card: 24, servo: MACH, exc: -5abMPP/57.3, out: c24, source: "card 24: f21 (excited by -5 alpha beta M^2 p/57.3 p0 so that f21 adds to f20)"}
  - {name: A_E, kind: summer, in: {c23: {R: 0.9979112358}, c24: {R: 0.9979112358}}, out: -E/4000, source: "cards 23, 24 into the fin load (ETL/4000, before g20)"}
  - {name: C71, kind: card, card: 71, servo: ALT, exc: -E/4000, out: c71, source: "card 71: g20"}
  - {name: A_ETL, kind: summer, in: {c71: 4}, out: ETL/1000, source: "card 71 into ETL/1,000"}
  - {name: C25, kind: card, card: 25, servo: MACH, exc: -2drMPP, out: c25, source: "card 25: CYdeltar (excited by -2 dr M^2 p/p0: sign reconstructed)"}
  - {name: C70, kind: card, card: 70, servo: ALT, exc: -2drMPP, out: c70, source: "card 70: g19"}
  - {name: A_G19, kind: summer, in: {c70: {R: 1.0}}, out: 2drg19MPP, source: "card 70 into card 26's input"}
  - {name: C26, kind: card, card: 26, servo: MACH, exc: 2drg19MPP, out: c26, source: "card 26: CYdeltar f19"}
  - {name: A_Y, kind: summer, in: {c20: {R: 0.9979112358}, c63: {R: 2.000584193}, ETL/1000: 0.1, c25: {R: 4.989556179}, c26: {R: 4.989556179}},
     out: Y/10000, source: "cards 20, 63, 25, 26 and the fin load into Y/10,000"}
  # beta'
  - {name: M_VDB, kind: multiplier, x: 2Vdot, y: -2b, k: 5, out: -Vdb/5, source: "V' beta"}
  - {name: A_BY, kind: summer, in: {100ctsp: 0.161, -Vdb/5: 0.04363001745, Y/10000: 2.923976608}, out: -0.5By,
     source: "g cos theta sin phi - V' beta/57.3 + Y/m; 2.924 = 0.5 x 10,000/m"}
  - {name: M_VZB, kind: multiplier, x: V/50, y: 2bdz, k: 10, out: Vzb, source: "reconstructed: division loop feedback"}
  - {name: HG_BD, kind: highgain, in: {-0.5By: 0.4584, Vzb: 1}, out: 2bdz, source: "reconstructed: 2 x 57.3 By/V by division"}
  - {name: M_AP, kind: multiplier, x: 2a, y: p/4, out: ap/200, source: "alpha p"}
  - {name: A_BD, kind: summer, in: {2bdz: 1, ap/200: 6.980802792, -r: 2}, out: -2bdot, source: "beta' = alpha p/57.3 - r + 57.3 By/V"}
