sheet: "3.6"
title: "Yaw equation: r'"
notes: |
  r' = (Ixz/Iz) p' + ((Ix - Iy)/Iz) pq/57.3 + 57.3 N/Iz   (sheet 1; solved with p', see sheet 3.5).
  Cn = (CnbR + Cnba alpha) beta + (CnrR + alpha Cnra)(1 - f22 g22) dr
       + (CnaR + alpha Cnaa)(1 - f23 g23) da + Cnp pb/2V + Cnr rb/2V   (sheet 1)
  from cards 27-32, 34, 36, 37, 72, 91, and the fin's elastic load on card 44's arm.
  The alpha terms of cards 30 and 34 are multiplied by alpha after their amplifiers
  (their outputs "-57.3 r'/20 alpha", "57.3 r'/2x10").  Load resistors set exactly
  (1.79775, 0.49938, 1.99750, 4.99376, 5.00111, 3.99952 for 1.8, 0.5, 2.0, 5.0, 5.0, 4.0).
nets:
  2dr:      {quantity: dr, unit: deg, scale: 2}
  r:        {quantity: r, unit: deg/s, scale: 1}
  c27:      {quantity: card 27 wiper, unit: V, scale: 1}
  c28:      {quantity: card 28 wiper, unit: V, scale: 1}
  c72:      {quantity: card 72 wiper, unit: V, scale: 1}
  -2drg22MPP: {quantity: dr g22 M^2 P/P0, unit: deg, scale: -2}
  c31:      {quantity: card 31 wiper, unit: V, scale: 1}
  -2drMPPe: {quantity: dr (1 - f22 g22) M^2 P/P0, unit: deg, scale: -2}
  c29:      {quantity: card 29 wiper, unit: V, scale: 1}
  c30:      {quantity: card 30 wiper, unit: V, scale: 1}
  c30amp:   {quantity: Cndra dr M^2 P/P0, unit: deg, scale: 10}
  m30:      {quantity: Cndra alpha dr M^2 P/P0, unit: deg^2, scale: 0.2}
  c32:      {quantity: card 32 wiper, unit: V, scale: 1}
  c34:      {quantity: card 34 wiper, unit: V, scale: 1}
  c34amp:   {quantity: Cnaa da M^2 P/P0, unit: deg, scale: 10}
  m34:      {quantity: Cnaa alpha da M^2 P/P0, unit: deg^2, scale: 0.2}
  c91:      {quantity: a rho/a0 rho0 r, unit: deg/s, scale: -1}
  rr:       {quantity: a rho/a0 rho0 r, unit: deg/s, scale: 1}
  c36:      {quantity: card 36 wiper, unit: V, scale: 1}
  c37:      {quantity: card 37 wiper, unit: V, scale: 1}
  c44:      {quantity: card 44 wiper, unit: V, scale: 1}
  -ra/10:   {quantity: aerodynamic r', unit: deg/s^2, scale: -0.1}
  rdot/10:  {quantity: rdot, unit: deg/s^2, scale: 0.1}
  -rdot/10: {quantity: rdot, unit: deg/s^2, scale: -0.1}
blocks:
  - {name: DR, kind: input, signal: {constant: 0}, out: 2dr, source: "rudder, 2 V per degree"}
  - {name: C27, kind: card, card: 27, servo: MACH, exc: 2bMPP, out: c27, source: "card 27: CnbetaR"}
  - {name: C28, kind: card, card: 28, servo: MACH, exc: 5abMPP/57.3, out: c28, source: "card 28: Cnalphabeta (excited by +5 alpha beta M^2 p/57.3 p0: sign reconstructed)"}
  - {name: C72, kind: card, card: 72, servo: ALT, exc: 2drMPP, out: c72, source: "card 72: g22"}
  - {name: A_G22, kind: summer, in: {c72: {R: 1.0}}, out: -2drg22MPP, source: "card 72 into card 31's input"}
  - {name: C31, kind: card, card: 31, servo: MACH, exc: -2drg22MPP, out: c31, source: "card 31: f22"}
  - {name: A_DRE, kind: summer, in: {2drMPP: 1, c31: 2}, out: -2drMPPe, source: "effective rudder -2 dr (1 - f22 g22) M^2 p/p0 (cards 29, 30)"}
  - {name: C29, kind: card, card: 29, servo: MACH, exc: -2drMPPe, out: c29, source: "card 29: CndeltarR"}
  - {name: C30, kind: card, card: 30, servo: MACH, exc: -2drMPPe, out: c30, source: "card 30: Cndeltar alpha"}
  - {name: A_C30, kind: summer, in: {c30: {R: 5.0}}, out: c30amp, source: "card 30 load resistor 5.0"}
  - {name: M_C30, kind: multiplier, x: c30amp, y: 2a, out: m30, source: "times alpha"}
  - {name: C32, kind: card, card: 32, servo: MACH, exc: -2daMPPe, out: c32, source: "card 32: CndeltaaR"}
  - {name: C34, kind: card, card: 34, servo: MACH, exc: -2daMPPe, out: c34, source: "card 34: Cnalphadeltaa (scale 10.0 per the errata; input read as the effective aileron)"}
  - {name: A_C34, kind: summer, in: {c34: {R: 2.0}}, out: c34amp, source: "card 34 load resistor 2.0"}
  - {name: M_C34, kind: multiplier, x: c34amp, y: 2a, out: m34, source: "times alpha"}
  - {name: C91, kind: card, card: 91, servo: ALT, exc: -r, out: c91, source: "card 91: a rho/a0 rho0, input r"}
  - {name: A_RR, kind: summer, in: {c91: {R: 1.0}}, out: rr, source: "card 36's input a rho r/a0 rho0 (the table prints -)"}
  - {name: C36, kind: card, card: 36, servo: MACH, exc: rr, out: c36, source: "card 36: M Cnr"}
  - {name: C37, kind: card, card: 37, servo: MACH, exc: pr/4, out: c37, source: "card 37: M Cnp"}
  - {name: C44, kind: card, card: 44, servo: MACH, exc: ETL/1000, out: c44, source: "card 44: elastic tail moment arm"}
  - {name: A_RA, kind: summer, in: {c27: {R: 1.797752809}, c28: {R: 0.4993757803}, c29: {R: 1.997503121}, m30: 1.747382199,
       c32: {R: 4.993757803}, m34: 1.747382199, c36: {R: 5.001114827}, c37: {R: 5.0}, c44: {R: 3.999523560}},
     out: -ra/10, source: "cards 27-32, 34, 36, 37, 44: the aerodynamic r'/10"}
  - {name: A_RD, kind: summer, in: {-ra/10: 1.003695917, -pa/40: 0.09926175952, pq/200: 0.2413890167},
     out: rdot/10, source: "r' = [r'aero + k2 p'aero + ((Ix-Iy)/Iz + k1 k2) pq/57.3] / (1 - k1 k2)"}
  - {name: A_MRD, kind: summer, in: {rdot/10: 1}, out: -rdot/10, source: "reconstructed: inverter"}
  - {name: I_R, kind: integrator, in: {-rdot/10: 10}, out: r, ic: 0, source: "r = integral of r'"}
