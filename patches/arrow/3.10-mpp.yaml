sheet: "3.10"
title: "M^2 p/p0 servo utilisation"
notes: |
  Dynamic pressure is 0.7 P0 (M^2 P/P0).  Card 93 (P/P0, altitude servo)
  excited by -8M^2 gives -8M^2 P/P0; the M^2P/P0 servo follows 40 M^2 P/P0
  (scale reconstructed: 1.0 at 40 V leaves room for M 1.5 at sea level), and
  its ganged pots multiply lift, drag and pitching moment by it.

# A servo multiplier's output is its shaft (40 V per unit M^2 P/P0) times y times k/100;
# an electronic one's is x y k/100.  The ten-figure literals are the values the patch
# has always run with; their comments give the exact values (5/57.3 is the name's).
constants:
  DEG: 57.3                 # degrees per radian, as the report takes them

nets:                       # scale: only where the name carries none, or rounds it
  c93:          {quantity: M^2 P/P0, unit: "1", scale: -8}      # card 93 on -8 M^2
  8M2P:         {quantity: M^2 P/P0, unit: "1"}
  mpp_shaft:    {quantity: M^2 P/P0, unit: "1", scale: 40}
  2bMPP:        {quantity: beta M^2 P/P0, unit: deg}
  -2bMPP:       {quantity: beta M^2 P/P0, unit: deg}
  5abMPP/57.3:  {quantity: alpha beta M^2 P/P0, unit: deg^2, scale: 0.0872600349}    # = 5/DEG
  -5abMPP/57.3: {quantity: alpha beta M^2 P/P0, unit: deg^2, scale: -0.0872600349}   # = -5/DEG
  2drMPP:       {quantity: dr M^2 P/P0, unit: deg}
  -2drMPP:      {quantity: dr M^2 P/P0, unit: deg}
  2daMPP:       {quantity: da M^2 P/P0, unit: deg}

blocks:
  - name: C93
    kind: card
    card: 93
    servo: ALT
    exc: -8M2
    out: c93
    source: "card 93: P/P0 excited by -8M^2"
  - name: A_MPP
    kind: summer
    in:
      c93: {R: 1.0}         # card 93, P/P0: -8 M^2 P/P0 (load 1.0 as printed)
    out: 8M2P
    source: "card 93 load resistor 1.0"
  - name: MPP
    kind: servo
    in:
      8M2P: 5               # 8 M^2 P/P0 into the 40 M^2 P/P0 shaft
    out: mpp_shaft
    source: "sheet 3.10 (reconstructed scale 40 V per unit)"

  # the lateral cards' excitations: beta, rudder, aileron and alpha beta times M^2 P/P0
  - name: M_BM
    kind: multiplier
    servo: MPP
    y: 2b
    k: 2.5                  # 40 M^2P/P0 times 2 beta, times 2.5/100
    out: 2bMPP
    source: "2 beta M^2 p/p0 (cards 20, 27)"
  - name: A_BM
    kind: summer
    in:
      2bMPP: 1              # inverter
    out: -2bMPP
    source: "-2 beta M^2 p/p0 (cards 23, 39)"
  - name: M_ABM
    kind: multiplier
    x: 2a
    y: 2bMPP
    k: 2.181500873          # 2 alpha times 2 beta M^2P/P0, into 5/57.3 = 100 x 5/DEG/(2 x 2)
    out: 5abMPP/57.3
    source: "5 alpha beta M^2 p/57.3 p0 (cards 22, 24, 28, 40, 63)"
  - name: A_ABM
    kind: summer
    in:
      5abMPP/57.3: 1        # inverter
    out: -5abMPP/57.3
    source: "reconstructed: inverter"
  - name: M_RM
    kind: multiplier
    servo: MPP
    y: 2dr
    k: 2.5                  # 40 M^2P/P0 times 2 dr, times 2.5/100
    out: 2drMPP
    source: "2 delta r M^2 p/p0 (cards 25, 41, 70, 72, 74)"
  - name: A_RM
    kind: summer
    in:
      2drMPP: 1             # inverter
    out: -2drMPP
    source: "reconstructed: inverter"
  - name: M_AM
    kind: multiplier
    servo: MPP
    y: 2da
    k: 2.5                  # 40 M^2P/P0 times 2 da, times 2.5/100
    out: 2daMPP
    source: "2 delta a M^2 p/p0 (card 73)"
