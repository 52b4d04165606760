sheet: "3.20"
title: "Aircraft display circuit: air data and the instrument lines"
notes: |
  The report keeps the title and, probably for this sheet (the only display entry
  left), the drawing title "B-1 RIG INSTRUMENT CIRCUIT, ISSUE 2, JAN 26/58"; of the
  circuit, nothing.  Its purpose is in the introduction: pilots' familiarisation
  "especially from the point of view of instrument display", and "an auxiliary
  instrument panel inside the cockpit" of the first aircraft.
  Air data (the report's card 57): impact pressure on the Mach servo, card 57
  (f(M) P0/M^2 = P0 qc/(M^2 P), scale 1/4,000, load 1.0) excited by a 40 M^2 P/P0 trunk
  (its printed input: the trunk the M^2 P/P0 servo's scale of sheet 3.10 was
  reconstructed to), into qc/100:  40 M^2P/P0 x f/4000 = qc/100.  The trunk is taken
  negative (-40 M^2 P/P0, from 8 M^2 P/P0 at gain 5) so that the inverting amplifier
  gives qc/100 positive, as printed.  Known answer: at M 0.9, 30,000 ft
  (P/P0 = .297, 40 M^2P/P0 = 9.623 V, card 57 at M 0.9 1806.1/4000) qc/100 = 4.345 V.
  Calibrated airspeed (reconstructed): a servo follows qc, and a card of its own on it
  (13 taps in lb/ft^2) gives CAS/1,000 kt, the sea-level pitot law the ASI's dial is
  calibrated to: qc = P0 ((1 + 0.2 (Vc/a0)^2)^3.5 - 1) below a0, the Rayleigh pitot
  formula above (P0 2116 lb/ft^2, a0 1116 ft/s = 661.2 kt, sheet 1); the tap at
  1889.4 lb/ft^2 is Vc = a0, the last at 5,100 lb/ft^2 (991 kt, a tap fraction of 0.99)
  lies past the envelope (a card driven past its last tap is an overload).
  Vertical speed: h' from the altitude integrator's own inputs (sheet 3.7), in ft/min.
  The instrument lines (reconstructed): each instrument has an amplifier of its own,
  so that an instrument's servo never loads a computing amplifier; each line's scale,
  instrument units per volt, is on its net (a negative scale: the line is inverted, and
  its instrument's servo reads it so).
    ASI           cas/10          CAS, kt               0.1 V per kt
    Machmeter     machmeter       M                     20 V per Mach
    altimeter     altimeter       h, ft                 -1 V per 1,000 ft
    VSI           vsi             h', ft/min            1 V per 1,000 ft/min
    attitude      pitch_attitude  theta, deg            -1 V per deg
                  bank_attitude   phi, deg              -0.5 V per deg
    heading       heading         psi, deg              -0.5 V per deg
    turn          turn_rate       psi', deg/s           2 V per deg/s
    g meter       g_meter         n_z, g                -10 V per g
    slip ball     slip            n_y, g (sheet 3.25)   10 V per g
    sideslip      sideslip        beta, deg             2 V per deg
  The Ay monitor's lamp (sheet 3.25) is the panel's warning light.

constants:
  DEG: 57.3                 # degrees per radian, as the report takes them

nets:                       # scale: only where the name carries none (card wipers need no line)
  -40M2P:         {quantity: M^2 P/P0, unit: "1"}
  qc/100:         {quantity: qc, unit: lb/ft^2}
  qc_shaft:       {quantity: qc, unit: lb/ft^2, scale: 0.01}
  cas/10:         {quantity: CAS, unit: kt}
  machmeter:      {quantity: M, unit: "1", scale: 20}
  altimeter:      {quantity: h, unit: ft, scale: -0.001}
  vsi:            {quantity: vertical speed, unit: ft/min, scale: 0.001}
  pitch_attitude: {quantity: theta, unit: deg, scale: -1}
  bank_attitude:  {quantity: phi, unit: deg, scale: -0.5}
  heading:        {quantity: psi, unit: deg, scale: -0.5}
  turn_rate:      {quantity: psidot, unit: deg/s, scale: 2}
  g_meter:        {quantity: nz, unit: g, scale: -10}
  slip:           {quantity: ny, unit: g, scale: 10}
  sideslip:       {quantity: beta, unit: deg, scale: 2}

blocks:
  # air data: card 57 on the Mach servo, the CAS card on a qc servo
  - name: A_40MPP
    kind: summer
    in:
      8M2P: 5               # 8 M^2 P/P0 (sheet 3.10) into -40 M^2 P/P0
    out: -40M2P
    source: "card 57's input trunk 40 M^2 P/P0 (taken negative, see the notes)"
  - name: C57
    kind: card
    card: 57
    servo: MACH
    exc: -40M2P
    out: c57
    source: "card 57: f(M) P0/M^2, impact pressure over M^2 P, times P0"
  - name: A_QC
    kind: summer
    in:
      c57: {R: 1.0}         # card 57, on -40 M^2 P/P0 (load 1.0 as printed)
    out: qc/100
    source: "card 57 into qc/100 (load 1.0)"
  - name: QCS
    kind: servo
    in:
      qc/100: 1             # qc
    out: qc_shaft
    source: "reconstructed: the impact-pressure servo of the ASI's line"
  - name: C_CAS
    kind: card
    servo: QCS
    exc: -ref
    taps: [0, 10, 40, 100, 200, 350, 550, 800, 1100, 1500, 1889.4, 3000, 5100]     # qc, lb/ft^2
    values: [0, 0.054284, 0.108295, 0.170386, 0.239044, 0.31261, 0.386236, 0.457989, 0.527002, 0.601373, 0.661207, 0.795785, 0.991281]   # CAS/1,000 kt
    out: c_cas
    source: "reconstructed: CAS of qc by the sea-level pitot laws (isentropic below a0, Rayleigh above)"
  - name: A_CAS
    kind: summer
    in:
      c_cas: 1              # -100 CAS/1,000 into CAS/10
    out: cas/10
    source: "reconstructed: the ASI's line, CAS/10 kt"

  # the instrument lines
  - name: A_IM
    kind: summer
    in:
      -20M: 1               # sheet 3.9
    out: machmeter
    source: "reconstructed: the Machmeter's line, 20 M"
  - name: A_IALT
    kind: summer
    in:
      h/800: 0.8            # h/800 into -h/1,000
    out: altimeter
    source: "reconstructed: the altimeter's line, -h/1,000"
  - name: A_IVSI
    kind: summer
    in:                     # h' from I_H's inputs (sheet 3.7): 60 x 800/1,000 = 48 times them
      -Vsin/10: 48 x 10/800                 # V sin theta
      Vacos/250: 48 x 250/(800 x DEG)       # -V (alpha/57.3) cos theta cos phi
      Vbcs/250: 48 x 250/(800 x DEG)        # -V (beta/57.3) cos theta sin phi
    out: vsi
    source: "reconstructed: the VSI's line, h' in 1,000 ft/min (sheet 3.7's h')"
  - name: A_ITH
    kind: summer
    in:
      2th: 0.5              # sheet 3.18
    out: pitch_attitude
    source: "reconstructed: the attitude indicator's pitch line, -theta"
  - name: A_IPH
    kind: summer
    in:
      phi/2: 1              # sheet 3.18
    out: bank_attitude
    source: "reconstructed: the attitude indicator's bank line, -phi/2"
  - name: A_IPS
    kind: summer
    in:
      psi/2: 1              # sheet 3.19
    out: heading
    source: "reconstructed: the compass's line, -psi/2"
  - name: A_ITR
    kind: summer
    in:
      -psid/2: 4            # sheet 3.18
    out: turn_rate
    source: "reconstructed: the turn needle's line, 2 psi'"
  - name: A_IG
    kind: summer
    in:
      10nz: 1               # sheet 3.1
    out: g_meter
    source: "reconstructed: the g meter's line, -10 n_z"
  - name: A_ISL
    kind: summer
    in:
      -10ny: 1              # sheet 3.25
    out: slip
    source: "reconstructed: the slip ball's line, 10 n_y"
  - name: A_IB
    kind: summer
    in:
      -2b: 1                # sheet 3.3
    out: sideslip
    source: "reconstructed: the sideslip indicator's line, 2 beta"
