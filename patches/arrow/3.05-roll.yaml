sheet: "3.5"
title: "Roll equation: p'"
notes: |
  p' = (Ixz/Ix)(r' + pq/57.3) + 57.3 L/Ix   (sheet 1; the OCR's "r" inside the
  bracket is r').  p' and r' hold each other; the two equations are solved for
  them explicitly here and on sheet 3.6 (reconstructed: p' = (A + k1 B)/(1 - k1 k2),
  k1 = Ixz/Ix, k2 = Ixz/Iz, A and B the rest of each equation):
  the aerodynamic parts of p'/40 and r'/10 are summed first, then combined.
  Cl = (ClbR + Clba alpha) beta + ClarR (1 - f23 g23) da + ClrR (1 - f24 g24) dr
       + ClpR (1 - f26 g26) pb/2V                                   (sheet 1)
  from cards 39-43, 45, 46 and 73-75, 86; the rolling moment of the fin's
  elastic load (the arm Z of sheet 1) has no value in the report and is left
  out.  Card 40's input (printed "57.3 M^2 p/p0") is read as 5 alpha beta M^2 p/57.3 p0,
  card 43's ("-2 alpha M^2 p/p0") as the effective aileron -2 da (1 - f23 g23) M^2 p/p0.
  Load resistors are the table's values set exactly (0.49979, 0.19991, 4.99789, 0.39938).
nets:
  c39:      {quantity: card 39 wiper, unit: V, scale: 1}
  c40:      {quantity: card 40 wiper, unit: V, scale: 1}
  c41:      {quantity: card 41 wiper, unit: V, scale: 1}
  c74:      {quantity: card 74 wiper, unit: V, scale: 1}
  -2drg24MPP: {quantity: dr g24 M^2 P/P0, unit: deg, scale: -2}
  c42:      {quantity: card 42 wiper, unit: V, scale: 1}
  c73:      {quantity: card 73 wiper, unit: V, scale: 1}
  -2dag23MPP: {quantity: da g23 M^2 P/P0, unit: deg, scale: -2}
  c35:      {quantity: card 35 wiper, unit: V, scale: 1}
  -2daMPPe: {quantity: da (1 - f23 g23) M^2 P/P0, unit: deg, scale: -2}
  c43:      {quantity: card 43 wiper, unit: V, scale: 1}
  c86:      {quantity: a rho/a0 rho0 p, unit: deg/s, scale: 0.25}
  -pr/4:    {quantity: a rho/a0 rho0 p, unit: deg/s, scale: -0.25}
  pr/4:     {quantity: a rho/a0 rho0 p, unit: deg/s, scale: 0.25}
  c75:      {quantity: card 75 wiper, unit: V, scale: 1}
  prg26/4:  {quantity: a rho/a0 rho0 p g26, unit: deg/s, scale: 0.25}
  c45:      {quantity: card 45 wiper, unit: V, scale: 1}
  c46:      {quantity: card 46 wiper, unit: V, scale: 1}
  -pa/40:   {quantity: aerodynamic p' , unit: deg/s^2, scale: -0.025}
  pq/200:   {quantity: p q, unit: deg^2/s^2, scale: 0.005}
  -pq/200:  {quantity: p q, unit: deg^2/s^2, scale: -0.005}
  pdot/40:  {quantity: pdot, unit: deg/s^2, scale: 0.025}
  -pdot/40: {quantity: pdot, unit: deg/s^2, scale: -0.025}
  p/4:      {quantity: p, unit: deg/s, scale: 0.25}
blocks:
  - {name: C39, kind: card, card: 39, servo: MACH, exc: -2bMPP, out: c39, source: "card 39: ClbetaR"}
  - {name: C40, kind: card, card: 40, servo: MACH, exc: -5abMPP/57.3, out: c40, source: "card 40: Clalphabeta (input read as -5 alpha beta M^2 p/57.3 p0)"}
  - {name: C41, kind: card, card: 41, servo: MACH, exc: 2drMPP, out: c41, source: "card 41: CldeltarR"}
  - {name: C74, kind: card, card: 74, servo: ALT, exc: 2drMPP, out: c74, source: "card 74: g24"}
  - {name: A_G24, kind: summer, in: {c74: {R: 1.0}}, out: -2drg24MPP, source: "card 74 into card 42's input"}
  - {name: C42, kind: card, card: 42, servo: MACH, exc: -2drg24MPP, out: c42, source: "card 42: Cldeltar f24"}
  - {name: C73, kind: card, card: 73, servo: ALT, exc: 2daMPP, out: c73, source: "card 73: g23"}
  - {name: A_G23, kind: summer, in: {c73: {R: 1.0}}, out: -2dag23MPP, source: "card 73 into card 35's input"}
  - {name: C35, kind: card, card: 35, servo: MACH, exc: -2dag23MPP, out: c35, source: "card 35: f23"}
  - {name: A_DAE, kind: summer, in: {2daMPP: 1, c35: 4}, out: -2daMPPe, source: "effective aileron -2 da (1 - f23 g23) M^2 p/p0 (cards 32, 34, 43)"}
  - {name: C43, kind: card, card: 43, servo: MACH, exc: -2daMPPe, out: c43, source: "card 43: CldeltaaR"}
  - {name: C86, kind: card, card: 86, servo: ALT, exc: p/4, out: c86, source: "card 86: a rho/a0 rho0, input p/4"}
  - {name: A_PR, kind: summer, in: {c86: {R: 1.0}}, out: -pr/4, source: "card 45's input -a rho p/4 a0 rho0"}
  - {name: A_PRP, kind: summer, in: {-pr/4: 1}, out: pr/4, source: "reconstructed: inverter (card 37)"}
  - {name: C75, kind: card, card: 75, servo: ALT, exc: -pr/4, out: c75, source: "card 75: g26"}
  - {name: A_G26, kind: summer, in: {c75: {R: 1.0}}, out: prg26/4, source: "card 75 into card 46's input"}
  - {name: C45, kind: card, card: 45, servo: MACH, exc: -pr/4, out: c45, source: "card 45: M ClpR"}
  - {name: C46, kind: card, card: 46, servo: MACH, exc: prg26/4, out: c46, source: "card 46: M ClpR f26"}
  - {name: A_PA, kind: summer, in: {c39: {R: 0.4997888309}, c40: {R: 0.1999122168}, c41: {R: 4.997888309},
       c42: {R: 4.997888309}, c43: {R: 0.4997888309}, c45: {R: 0.3993781845}, c46: {R: 0.3993781845}},
     out: -pa/40, source: "cards 39-43, 45, 46: the aerodynamic p'/40"}
  - {name: M_PQ, kind: multiplier, x: p/4, y: 2q, out: pq/200, source: "p q"}
  - {name: A_MPQ, kind: summer, in: {pq/200: 1}, out: -pq/200, source: "reconstructed: inverter"}
  - {name: A_PD, kind: summer, in: {-pa/40: 1.003695917, -ra/10: 0.03737165647, -pq/200: 0.004008286491},
     out: pdot/40, source: "p' = [p'aero + k1 r'aero + k1 (1 + (Ix-Iy)/Iz) pq/57.3] / (1 - k1 k2)"}
  - {name: A_MPD, kind: summer, in: {pdot/40: 1}, out: -pdot/40, source: "reconstructed: inverter"}
  - {name: I_P, kind: integrator, in: {-pdot/40: 10}, out: p/4, ic: 0, source: "p = integral of p' (p/4 as the report's cards take it)"}
