sheet: "3.9"
title: "Reeves servo utilisation: the Mach and altitude servos"
card_set: cg29
notes: |
  Longitudinal flight so far.  The altitude servo follows h; the Mach servo
  follows M, which card 84 (1/a, on the altitude servo) forms from V.
  Shaft scales: altitude h/800 V per ft (card 65's follow-up, 1/80,000 of
  100 V; the table prints the output as h/3,200, which that scale does not
  give), Mach 40 V per Mach (cards 1 and 33, 0.4 x 100 V).

nets:                       # scale: only where the name carries none (card wipers need no line)
  -V/50:      {quantity: V, unit: ft/s}
  V/50:       {quantity: V, unit: ft/s}
  h/800:      {quantity: h, unit: ft}
  alt_shaft:  {quantity: h, unit: ft, scale: 0.00125}       # = 1/800
  c84:        {quantity: M, unit: "1", scale: -10}          # card 84 on -V/50
  10M:        {quantity: M, unit: "1"}
  mach_shaft: {quantity: M, unit: "1", scale: 40}
  -20M:       {quantity: M, unit: "1"}
  20M:        {quantity: M, unit: "1"}
  c55:        {quantity: M^2, unit: "1", scale: 8}          # card 55 on 20 M
  -8M2:       {quantity: M^2, unit: "1"}
  8M2:        {quantity: M^2, unit: "1"}
  c56:        {quantity: M^3, unit: "1", scale: 3.2}        # card 56 on 8 M^2
  -3.2M3:     {quantity: M^3, unit: "1"}
  3.2M3:      {quantity: M^3, unit: "1"}

blocks:
  - name: A_V
    kind: summer
    in:
      -V/50: 1              # inverter
    out: V/50
    source: "reconstructed: inverter for the division loops (sheet 3.1)"

  # the altitude servo, and M from V on it
  - name: ALT
    kind: servo
    in:
      h/800: 1              # h, from sheet 3.7
    out: alt_shaft
    source: "sheet 3.9: altitude servo, follow-up card 65"
  - name: C84
    kind: card
    card: 84
    servo: ALT
    exc: -V/50
    out: c84
    source: "card 84: 500/a excited by -V/50 gives -10M"
  - name: A_M
    kind: summer
    in:
      c84: {R: 1.0}         # card 84, 500/a: -10 M (load 1.0 as printed)
    out: 10M
    source: "card 84 load resistor 1.0"

  # the Mach servo, and the powers of M on it
  - name: MACH
    kind: servo
    in:
      10M: 4                # 10 M into the 40 M shaft
    out: mach_shaft
    source: "sheet 3.9: Mach servo, follow-up cards 1 and 33 (40M)"
  - name: A_20M
    kind: summer
    in:
      10M: 2                # 10 M into -20 M
    out: -20M
    source: "reconstructed: the 20M trunk of cards 55, 77, 80"
  - name: A_20MP
    kind: summer
    in:
      -20M: 1               # inverter
    out: 20M
    source: "reconstructed: inverter"
  - name: C55
    kind: card
    card: 55
    servo: MACH
    exc: 20M
    out: c55
    source: "card 55: M (0.4) excited by 20M gives 8M^2"
  - name: A_8M2
    kind: summer
    in:
      c55: {R: 1.0}         # card 55, M: 8 M^2 (load 1.0 as printed)
    out: -8M2
    source: "card 55 load resistor 1.0"
  - name: A_8M2P
    kind: summer
    in:
      -8M2: 1               # inverter
    out: 8M2
    source: "reconstructed: inverter"
  - name: C56
    kind: card
    card: 56
    servo: MACH
    exc: 8M2
    out: c56
    source: "card 56: M (0.4) excited by 8M^2 gives 3.2M^3"
  - name: A_3M3
    kind: summer
    in:
      c56: {R: 1.0}         # card 56, M: 3.2 M^3 (load 1.0 as printed)
    out: -3.2M3
    source: "card 56 load resistor 1.0"
  - name: A_3M3P
    kind: summer
    in:
      -3.2M3: 1             # inverter
    out: 3.2M3
    source: "reconstructed: inverter"
