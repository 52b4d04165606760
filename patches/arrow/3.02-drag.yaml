sheet: "3.2"
title: "Drag equation: V'"
notes: |
  V' = V alpha (alpha' - q)/57.3^2 - g sin theta + T/m + Fx/m     (sheet 1; the OCR's
  "g theta/57.3" is g sin theta; the thrust inclination i is not given: cos i = 1),
  Fx = L alpha/57.3 - D.
  CD = [6] + [7] CL^2 + 2 [8] CL + [9] CL de + [10] de^2 into 200 CD (cards 6-10, as
  the card table wires them; card 9 is excited by -2 CL de so that G enters with
  the sign of sheet 1's + G CL de).
nets:
  50CL:     {quantity: CL, unit: "1", scale: 50}
  50CL2:    {quantity: CL^2, unit: "1", scale: 50}
  -2CLde:   {quantity: CL de, unit: deg, scale: -2}
  4de2/50:  {quantity: de^2, unit: deg^2, scale: 0.08}
  c6:       {quantity: card 6 wiper, unit: V, scale: 1}
  c7:       {quantity: card 7 wiper, unit: V, scale: 1}
  c8:       {quantity: card 8 wiper, unit: V, scale: 1}
  c9:       {quantity: card 9 wiper, unit: V, scale: 1}
  c10:      {quantity: card 10 wiper, unit: V, scale: 1}
  -200CD:   {quantity: CD, unit: "1", scale: -200}
  -40CDa:   {quantity: CD alpha, unit: deg, scale: -40}
  4CLa:     {quantity: CL alpha, unit: deg, scale: 4}
  -200CX:   {quantity: CL alpha/57.3 - CD, unit: "1", scale: -200}
  -400MPPCX: {quantity: M^2 P/P0 (CL alpha/57.3 - CD), unit: "1", scale: -400}
  -Va/250:  {quantity: V alpha, unit: ft/s deg, scale: -0.004}
  -VaAdz:   {quantity: V alpha (alphadot - q), unit: ft/s deg^2/s, scale: -0.0008, scale_in_name: false,
             note: "a label, not the report's scaling: the product is -V alpha (alpha' - q)/1250"}
  2Vdot:    {quantity: Vdot, unit: ft/s^2, scale: 2}
blocks:
  - {name: A_50CL, kind: summer, in: {-20CL: 2.5}, out: 50CL, source: "card 8's input 50 CL"}
  - {name: M_CL2, kind: multiplier, x: -20CL, y: -20CL, k: 12.5, out: 50CL2, source: "card 7's input 50 CL^2"}
  - {name: M_CLDE, kind: multiplier, x: -20CL, y: 2de, k: 5, out: -2CLde, source: "card 9's input (sign: see notes)"}
  - {name: M_DE2, kind: multiplier, x: 2de, y: 2de, k: 2, out: 4de2/50, source: "card 10's input 4 de^2/50"}
  - {name: C6, kind: card, card: 6, servo: MACH, exc: +ref, out: c6, source: "card 6: CD0 + C E^2, 100 V"}
  - {name: C7, kind: card, card: 7, servo: MACH, exc: 50CL2, out: c7, source: "card 7: C"}
  - {name: C8, kind: card, card: 8, servo: MACH, exc: 50CL, out: c8, source: "card 8: C E"}
  - {name: C9, kind: card, card: 9, servo: MACH, exc: -2CLde, out: c9, source: "card 9: G"}
  - {name: C10, kind: card, card: 10, servo: MACH, exc: 4de2/50, out: c10, source: "card 10: H"}
  - {name: A_CD, kind: summer, in: {c6: {R: 10.0}, c7: {R: 0.5}, c8: {R: 5.0}, c9: {R: 2.0}, c10: {R: 4.0}},
     out: -200CD, source: "cards 6-10 into 200 CD (load resistors of the card table)"}
  - {name: M_CDA, kind: multiplier, x: -200CD, y: 2a, k: 10, out: -40CDa, source: "reconstructed: D alpha for Fz (lift sheet)"}
  - {name: M_CLA, kind: multiplier, x: -20CL, y: -2a, k: 10, out: 4CLa, source: "reconstructed: L alpha for Fx"}
  - {name: A_CX, kind: summer, in: {4CLa: 0.8726003490, -200CD: 1}, out: -200CX, source: "CL alpha/57.3 - CD"}
  - {name: M_X, kind: multiplier, servo: MPP, y: -200CX, k: 5, out: -400MPPCX, source: "sheet 3.10: M^2 P/P0 servo pot"}
  - {name: M_VA, kind: multiplier, x: -V/50, y: 2a, k: 10, out: -Va/250, source: "V alpha"}
  - {name: M_VAAD, kind: multiplier, x: -Va/250, y: 2adq, k: 10, out: -VaAdz, source: "V alpha (alpha' - q)"}
  - {name: A_VD, kind: summer, in: {-VaAdz: 0.7614313691, 100sin: 0.644, -400MPPCX: 5.305467836, -T/1000: 1.169590643},
     out: 2Vdot, source: "sheet 1: V'; gains 2x1250/57.3^2, 2g/100, 2(0.7 P0 S/m)/400, 2000/m"}
  - {name: I_V, kind: integrator, in: {2Vdot: 0.01}, out: -V/50, ic: -17.91, source: "V = integral of V' (the report's -V/50 trunk)"}
