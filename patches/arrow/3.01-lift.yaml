sheet: "3.1"
title: "Lift equation: alpha' and the normal load factor"
notes: |
  alpha' = q + (57.3/V) (g cos theta - V' alpha/57.3 + Fz/m)      (sheet 1; the OCR's
  "alpha double-dot" is alpha'), Fz = -L - D alpha/57.3 (lift and drag resolved
  into body axes with small alpha).
  CL = CLaE (alpha - a0E)/57.3 + CLdeE de/57.3; CLaE = [2] - [3] g1, a0E = [58] - [59] g2,
  CLdeE = [4] - [5] g3 (cards 2-5, 58, 59, 66, 67, 92).  Cards feed their amplifiers
  through the load resistors of the card table; where the table's input sign
  cannot give the printed output, the sign that gives sheet 1's equation is
  used and the block says so.
  57.3/V is formed by a division loop: a high-gain amplifier balances Bz against
  V times its own output (reconstructed: the report names no 1/V servo).
nets:
  2de:        {quantity: de, unit: deg, scale: 2}
  2a:         {quantity: alpha, unit: deg, scale: 2}
  -2a:        {quantity: alpha, unit: deg, scale: -2}
  -2adot:     {quantity: alphadot, unit: deg/s, scale: -2}
  2adq:       {quantity: alphadot - q, unit: deg/s, scale: 2}
  -pb/200:    {quantity: p beta, unit: deg^2/s, scale: -0.005}
  2adz:       {quantity: 57.3 Bz/V, unit: deg/s, scale: 2}
  c58:        {quantity: card 58 wiper, unit: V, scale: 1}
  c92:        {quantity: g2, unit: "1", scale: 100}
  -50g2:      {quantity: g2, unit: "1", scale: -50}
  c59:        {quantity: card 59 wiper, unit: V, scale: 1}
  -2a0:       {quantity: alpha0E, unit: deg, scale: -2}
  -2(a-a0):   {quantity: alpha - alpha0E, unit: deg, scale: -2}
  c2:         {quantity: card 2 wiper, unit: V, scale: 1}
  c66:        {quantity: card 66 wiper, unit: V, scale: 1}
  2(a-a0)g1:  {quantity: (alpha - alpha0E) g1, unit: deg, scale: 2}
  c3:         {quantity: card 3 wiper, unit: V, scale: 1}
  20CLa:      {quantity: CL(alpha), unit: "1", scale: 20}
  c4:         {quantity: card 4 wiper, unit: V, scale: 1}
  c67:        {quantity: card 67 wiper, unit: V, scale: 1}
  -2deg3:     {quantity: de g3, unit: deg, scale: -2}
  c5:         {quantity: card 5 wiper, unit: V, scale: 1}
  -20CL:      {quantity: CL, unit: "1", scale: -20}
  20CZ:       {quantity: CL + CD alpha/57.3, unit: "1", scale: 20}
  80MPPCZ:    {quantity: M^2 P/P0 (CL + CD alpha/57.3), unit: "1", scale: 80}
  -80MPPCZ:   {quantity: M^2 P/P0 (CL + CD alpha/57.3), unit: "1", scale: -80}
  -Vda/5:     {quantity: Vdot alpha, unit: deg ft/s^2, scale: -0.2}
  -0.5Bz:     {quantity: Bz, unit: ft/s^2, scale: -0.5}
  Vz:         {quantity: V (alphadot - q) / 250, unit: V, scale: 1}
  10nz:       {quantity: nz, unit: g, scale: 10}
blocks:
  - {name: DE, kind: input, signal: {constant: 0}, out: 2de, source: "elevator, 2 V per degree (cards 4, 16)"}
  - {name: I_A, kind: integrator, in: {-2adot: 1}, out: 2a, ic: 0, source: "alpha = integral of alpha'"}
  - {name: A_MA, kind: summer, in: {2a: 1}, out: -2a, source: "reconstructed: inverter"}
  - {name: A_AD, kind: summer, in: {2q: 1, 2adz: 1, -pb/200: 6.980802792}, out: -2adot, source: "alpha' = q - p beta/57.3 + (57.3/V) Bz (sheet 3.1's sign of p beta)"}
  - {name: M_PB, kind: multiplier, x: p/4, y: -2b, out: -pb/200, source: "p beta"}
  - {name: A_ADQ, kind: summer, in: {-2adot: 1, 2q: 1}, out: 2adq, source: "alpha' - q, for the drag sheet"}
  # alpha0E = [58] - [59] g2
  - {name: C58, kind: card, card: 58, servo: MACH, exc: +ref, out: c58, source: "card 58: alpha0, 100 V"}
  - {name: C92, kind: card, card: 92, servo: ALT, exc: +ref, out: c92, source: "card 92: g2, 100 V gives 100 g2"}
  - {name: A_G2, kind: summer, in: {c92: 0.5}, out: -50g2, source: "card 59's input -50 g2 (gain 0.5: reconstructed)"}
  - {name: C59, kind: card, card: 59, servo: MACH, exc: -50g2, out: c59, source: "card 59: alpha0 f2, input -50 g2"}
  - {name: A_A0, kind: summer, in: {c58: {R: 10.0}, c59: {R: 10.0}}, out: -2a0, source: "cards 58, 59 into 2 alpha0 (load 10.0 each)"}
  - {name: A_AA0, kind: summer, in: {2a: 1, -2a0: 1}, out: -2(a-a0), source: "-2(alpha - alpha0), card 2's input"}
  # CL(alpha) = ([2] - [3] g1)(alpha - alpha0E)/57.3
  - {name: C2, kind: card, card: 2, servo: MACH, exc: -2(a-a0), out: c2, source: "card 2: CLalphaR"}
  - {name: C66, kind: card, card: 66, servo: ALT, exc: -2(a-a0), out: c66, source: "card 66: g1, input -2(alpha - alpha0)"}
  - {name: A_G1, kind: summer, in: {c66: {R: 1.0}}, out: 2(a-a0)g1, source: "card 66 into +2(alpha - alpha0) g1, card 3's input"}
  - {name: C3, kind: card, card: 3, servo: MACH, exc: 2(a-a0)g1, out: c3, source: "card 3: CLalphaR f1"}
  - {name: A_CLA, kind: summer, in: {c2: {R: 1.0}, c3: {R: 4.0}}, out: 20CLa,
     source: "cards 2 and 3 (loads 1.0, 4.0): 20 CL from alpha"}
  # CL = CL(alpha) + ([4] - [5] g3) de/57.3
  - {name: C4, kind: card, card: 4, servo: MACH, exc: 2de, out: c4, source: "card 4: CLdeltaE (its scale gives 20 V per unit CL, not the printed 40CL)"}
  - {name: C67, kind: card, card: 67, servo: ALT, exc: 2de, out: c67, source: "card 67: g3, input 2 de"}
  - {name: A_G3, kind: summer, in: {c67: {R: 1.0}}, out: -2deg3, source: "card 67 into -2 de g3, card 5's input"}
  - {name: C5, kind: card, card: 5, servo: MACH, exc: -2deg3, out: c5, source: "card 5: CLdeltaE f3"}
  - {name: A_CL, kind: summer, in: {20CLa: 1, c4: {R: 4.0}, c5: {R: 4.0}}, out: -20CL, source: "cards 2-5: -20 CL"}
  # Fz/m = -(0.7 P0 S/m) M^2P/P0 (CL + CD alpha/57.3)
  - {name: A_CZ, kind: summer, in: {-20CL: 1, -40CDa: 0.00872600349}, out: 20CZ, source: "reconstructed: CL + CD alpha/57.3 (lift and drag into body axes)"}
  - {name: M_LZ, kind: multiplier, servo: MPP, y: 20CZ, k: 10, out: 80MPPCZ, source: "sheet 3.10: M^2 P/P0 servo pot"}
  - {name: A_LZ, kind: summer, in: {80MPPCZ: 1}, out: -80MPPCZ, source: "reconstructed: inverter"}
  - {name: M_VDA, kind: multiplier, x: 2Vdot, y: -2a, k: 5, out: -Vda/5, source: "V' alpha (sheet 1)"}
  - {name: A_BZ, kind: summer, in: {100ctcp: 0.161, -Vda/5: 0.04363001745, -80MPPCZ: 6.631834795},
     out: -0.5Bz, source: "g cos theta cos phi - V' alpha/57.3 + Fz/m; 6.6318 = (0.7 P0 S/m) / 80 x 0.5"}
  # 57.3 Bz / V by division
  - {name: M_VZ, kind: multiplier, x: V/50, y: 2adz, k: 10, out: Vz, source: "reconstructed: division loop feedback"}
  - {name: HG_AD, kind: highgain, in: {-0.5Bz: 0.4584000000, Vz: 1}, out: 2adz,
     source: "reconstructed: 2 x 57.3 Bz / V = 250 k Bz/V, k = 0.4584"}
  - {name: A_NZ, kind: summer, in: {-80MPPCZ: 4.119152047}, out: 10nz, source: "normal load factor -Fz/(m g), 10 V per g"}
