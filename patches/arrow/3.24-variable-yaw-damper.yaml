sheet: "3.24"
title: "Variable gain yaw damper: 3.23's feedback with its gain scheduled on dynamic pressure"
notes: |
  The report keeps only the heading "VARIABLE GAIN YAW DAMPER CIRCUIT".  Reconstructed
  here: the feedback of sheet 3.23 (lateral acceleration and washed-out yaw rate, pots
  K11 and K12) times a gain G scheduled on M^2 P/P0, the dynamic pressure over
  0.7 P0, by a card of its own on the M^2 P/P0 servo of sheet 3.10 (the machine's way:
  a function of a servo's shaft, excited by the signal it multiplies).  The interconnect
  terms (K13, K14) are a ratio of rudder to aileron and are not scheduled.
  Why a schedule: the yaw damper's loop gain grows with the dynamic pressure (the
  rudder's moment per degree, and the rudder's own side force, which the accelerometer
  feeds back), while the airframe's need for it does not.  With the fixed gain (G = 1)
  the Dutch roll at M 0.9, sea level (M^2P/P0 = 0.81) is a 7 rad/s oscillation of
  damping 0.08, the accelerometer loop nearly unstable; at low dynamic pressure the
  rudder is weak.  The card (reconstructed; the report gives no schedule):
    G = 1.2 at zero dynamic pressure, falling linearly to 1.0 at M^2P/P0 = 0.3, held at
    1.0 to 0.5, then (0.5/(M^2P/P0))^1.5 (0.49 at 0.8, 0.09 at 2.5),
  the 13 taps rounded to two figures of G; a power 1.5 rather than 1/q, because both
  the rudder's moment and the accelerometer's pickup of the rudder's own side force grow
  with q.  With it the Dutch roll's damping ratio is 0.46-0.75 at the envelope points of
  the targets (M 0.3/5,000 ft to M 2.5/60,000 ft) and 0.3 at M 0.9, sea level and at
  M 1.1, 10,000 ft.  The card's fractions are G/1.25: the range 1.25 is the gain of the
  amplifier after the card.
  ENG_VY is the switch: in (+100 V), sheet 3.23's relay SW_VG takes this scheduled
  feedback in place of the fixed one, and its engage relay SW_YV passes the damper.

constants:
  RANGE: 1.25               # the gain at a tap fraction of 1

nets:                       # scale: only where the name carries none
  eng_yawvar: {quantity: yaw-variable engage, unit: V, scale: 1}
  -2drv:      {quantity: yaw feedback scheduled variable, unit: deg}

blocks:
  - name: C_VG
    kind: card
    servo: MPP              # the M^2 P/P0 servo, sheet 3.10 (40 V per unit)
    exc: 2drf               # sheet 3.23's feedback, 2 V per degree of rudder
    taps: [0.0, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.5, 2.5]        # M^2 P/P0
    values: [0.96, 0.936, 0.904, 0.88, 0.856, 0.8, 0.8, 0.8, 0.608, 0.392, 0.28, 0.152, 0.072]  # G/1.25
    out: c_vg
    source: "reconstructed: the gain schedule, G(M^2 P/P0)/1.25 (see the notes)"
  - name: A_VG
    kind: summer
    in:
      c_vg: RANGE           # times the range
    out: -2drv
    source: "reconstructed: the scheduled feedback, -G (100 K11 ny' + 10 K12 W)"
  - name: ENG_VY
    kind: input
    signal: {constant: 0}
    out: eng_yawvar
    source: "reconstructed: the engage switch: 0 V out, +100 V in (settings: dampers)"
