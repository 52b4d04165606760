sheet: "3.4"
title: "Pitch equation: q'"
notes: |
  q' = 57.3 x 140.78 (M^2 P/P0) CM + 1.907 (a rho/a0 rho0)(M CMq q + M CMalphadot alpha')
  (sheet 1 and the sheet's notes, wings level; e T, the thrust-offset moment, is
  not given).  Cards 13-17 and 60 sum into the CM amplifier at 505 V per unit
  CM (-P0 q'/16 P M^2 in the card table); the M^2 P/P0 servo multiplies it.
  Cards 18 and 19 (M x CMq, M x CMalphadot) are excited through the a rho/a0 rho0
  cards 87 (input q) and 89 (input alpha').
  The g10 card is excited by 2 de (reconstructed; the table's "K1 CMde + K2 CMde^2"
  and card 17's "-2 de' g10" disagree).  Card 60's load resistor is taken as
  1.0, not the printed 2.0 (see cards/cg29.errata.yaml, card 60), and, like
  cards 16 and 17, set to the exact value its rounding stands for.
nets:
  c68:     {quantity: g9, unit: "1", scale: -100}
  50g9:    {quantity: g9, unit: "1", scale: 50}
  -40CLa:  {quantity: CL(alpha), unit: "1", scale: -40}
  40CLa:   {quantity: CL(alpha), unit: "1", scale: 40}
  c69:     {quantity: de g10, unit: deg, scale: 2}
  -2deg10: {quantity: de g10, unit: deg, scale: -2}
  -4de2/50: {quantity: de^2, unit: deg^2, scale: -0.08}
  c13:     {quantity: card 13 wiper, unit: V, scale: 1}
  c14:     {quantity: card 14 wiper, unit: V, scale: 1}
  c15:     {quantity: card 15 wiper, unit: V, scale: 1}
  c16:     {quantity: card 16 wiper, unit: V, scale: 1}
  c17:     {quantity: card 17 wiper, unit: V, scale: 1}
  c60:     {quantity: card 60 wiper, unit: V, scale: 1}
  505CM:   {quantity: CM, unit: "1", scale: 505}
  1010MPPCM: {quantity: M^2 P/P0 CM, unit: "1", scale: 1010}
  c87:     {quantity: a rho/a0 rho0 q, unit: deg/s, scale: 2}
  -2qr:    {quantity: a rho/a0 rho0 q, unit: deg/s, scale: -2}
  c89:     {quantity: a rho/a0 rho0 alphadot, unit: deg/s, scale: -2}
  2adr:    {quantity: a rho/a0 rho0 alphadot, unit: deg/s, scale: 2}
  c18:     {quantity: card 18 wiper, unit: V, scale: 1}
  c19:     {quantity: card 19 wiper, unit: V, scale: 1}
  -0.2qdot: {quantity: qdot, unit: deg/s^2, scale: -0.2}
  2q:      {quantity: q, unit: deg/s, scale: 2}
  rp/400:  {quantity: r p, unit: deg^2/s^2, scale: 0.0025}
  -p2/1600: {quantity: p^2, unit: deg^2/s^2, scale: -0.000625}
  -2q:     {quantity: q, unit: deg/s, scale: -2}
blocks:
  - {name: C68, kind: card, card: 68, servo: ALT, exc: -ref, out: c68, source: "card 68: g9, -100 V"}
  - {name: A_G9, kind: summer, in: {c68: 0.5}, out: 50g9, source: "card 14's input +50 g9 (gain 0.5: reconstructed)"}
  - {name: A_40CLA, kind: summer, in: {20CLa: 2}, out: -40CLa, source: "card 15's input 40 CL(alpha)"}
  - {name: A_40CLAP, kind: summer, in: {-40CLa: 1}, out: 40CLa, source: "reconstructed: inverter"}
  - {name: C69, kind: card, card: 69, servo: ALT, exc: 2de, out: c69, source: "card 69: g10 (excitation reconstructed, see notes)"}
  - {name: A_G10, kind: summer, in: {c69: {R: 1.0}}, out: -2deg10, source: "card 17's input -2 de g10"}
  - {name: A_DE2N, kind: summer, in: {4de2/50: 1}, out: -4de2/50, source: "card 60's input -4 de^2/50"}
  - {name: C13, kind: card, card: 13, servo: MACH, exc: -ref, out: c13, source: "card 13: CM0"}
  - {name: C14, kind: card, card: 14, servo: MACH, exc: 50g9, out: c14, source: "card 14: CM0 f9"}
  - {name: C15, kind: card, card: 15, servo: MACH, exc: 40CLa, out: c15, source: "card 15: (a.c. - c.g.)/c"}
  - {name: C16, kind: card, card: 16, servo: MACH, exc: 2de, out: c16, source: "card 16: CMdeltaE"}
  - {name: C17, kind: card, card: 17, servo: MACH, exc: -2deg10, out: c17, source: "card 17: CMdeltaE f10"}
  - {name: C60, kind: card, card: 60, servo: MACH, exc: -4de2/50, out: c60, source: "card 60: CMde^2 (scale 6300 per the errata)"}
  - {name: A_CM, kind: summer, in: {c13: {R: 4.0}, c14: {R: 5.0}, c15: {R: 0.4}, c16: {R: 0.4992475248}, c17: {R: 1.996990099}, c60: {R: 0.9980198020}},
     out: 505CM, source: "cards 13-17, 60 into 505 CM. Load resistors as the card table prints them for 13-15; for 16, 17 and 60 the printed 0.5, 2.0 and (erratum) 1.0 are those values rounded: 2 x 2.2/0.49925, 2 x 8.8/1.99699 and 0.08 x 6300/0.99802 give exactly 505/57.3, 505/57.3 and 505 (the rounded ones are 0.15 % off)"}
  - {name: M_CM, kind: multiplier, servo: MPP, y: 505CM, k: 5, out: 1010MPPCM, source: "sheet 3.10: M^2 P/P0 servo pot"}
  - {name: C87, kind: card, card: 87, servo: ALT, exc: 2q, out: c87, source: "card 87: a rho/a0 rho0, input q"}
  - {name: A_QR, kind: summer, in: {c87: {R: 1.0}}, out: -2qr, source: "card 18's input -a rho q/a0 rho0"}
  - {name: C89, kind: card, card: 89, servo: ALT, exc: -2adot, out: c89, source: "card 89: a rho/a0 rho0, input alpha'"}
  - {name: A_ADR, kind: summer, in: {c89: {R: 1.0}}, out: 2adr, source: "card 19's input a rho alpha'/a0 rho0"}
  - {name: C18, kind: card, card: 18, servo: MACH, exc: -2qr, out: c18, source: "card 18: M CMq"}
  - {name: C19, kind: card, card: 19, servo: MACH, exc: 2adr, out: c19, source: "card 19: M CMalphadot"}
  - {name: A_QD, kind: summer, in: {c18: {R: 1.0}, c19: {R: 2.0}, 1010MPPCM: 1.597365149, rp/400: 1.355962620, -p2/1600: 0.1607917558},
     out: -0.2qdot, source: "q'; 1.5974 = 0.2 x 57.3 x 140.78 / 1010; the inertia terms (Iz-Ix)/Iy rp/57.3 - Ixz/Iy p^2/57.3"}
  - {name: M_RP, kind: multiplier, x: r, y: p/4, out: rp/400, source: "r p (inertia coupling)"}
  - {name: M_PP, kind: multiplier, x: p/4, y: -p/4, out: -p2/1600, source: "p^2 (inertia coupling)"}
  - {name: I_Q, kind: integrator, in: {-0.2qdot: 10}, out: 2q, ic: 0, source: "q = integral of q'"}
  - {name: A_MQ, kind: summer, in: {2q: 1}, out: -2q, source: "reconstructed: inverter"}
