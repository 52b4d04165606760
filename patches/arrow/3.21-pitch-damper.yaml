sheet: "3.21"
title: "Fixed gain pitch damper"
notes: |
  The report keeps the title, the drawing's title block ("C-105 PITCH DAMPER", N.W.,
  Aug 30 1957) and four numbers on it: "delta/omega = 100, S_dE = 133, S_dE^2 = 1,
  S_dE^3 = 10".  Their meaning is lost (a gain range with a lost decimal point, an
  actuator's scalings, or a stick gearing are all possible readings), and none is used:
  they are kept below as the sheet's constants, unread by any block.
  The damper (reconstructed): a pitch-rate gyro's q, through the gain pot P_KQ, as an
  elevator command added to the pilot's by the elevator actuator (sheet 3.1):
    de_damper = clamp(KQ q, -+5 deg),  KQ = 0.45 deg of elevator per deg/s,
  positive because positive elevator pitches nose down (cards 16, 17).  KQ is chosen to
  hold the short period's damping ratio at 0.35 or more over the envelope points of the
  targets (M 0.3/5,000 ft to M 2.5/60,000 ft): the airframe's is 0.07-0.36, and the
  fixed gain must be enough at M 2.0/50,000 ft and M 2.5/60,000 ft (0.37, 0.38 with it),
  where the elevator is weakest; at M 0.9/30,000 ft it overdamps the short period
  (two real roots, 0.20 s and 0.34 s).  The authority (+-5 deg, reconstructed) is
  several times what the dampers ask in the doublets of the scenarios (under 1 deg).
  ENG_PD is the engage switch: 0 V out (the relay passes ground: the elevator is the
  pilot's, bit for bit), +100 V in; settings(dampers) sets it.

constants:
  DELTA_OMEGA: 100          # the drawing's delta/omega, as printed (meaning unknown; unused)
  S_DE: 133                 # the drawing's S_dE, as printed (unused)
  S_DE2: 1                  # the drawing's S_dE^2, as printed (unused)
  S_DE3: 10                 # the drawing's S_dE^3, as printed (unused)
  KQ: 0.45                  # deg of elevator per deg/s of q (reconstructed)
  AUTHORITY: 5              # deg (reconstructed)

nets:                       # scale: only where the name carries none
  eng_pitch:  {quantity: pitch engage, unit: V, scale: 1}
  -2deq:      {quantity: de pitch damper demand, unit: deg}
  2deq:       {quantity: de pitch damper demand, unit: deg}
  2deql:      {quantity: de pitch damper limited, unit: deg}

blocks:
  - name: P_KQ
    kind: pot
    in: -2q                 # -q from sheet 3.4, 2 V per deg/s
    k: KQ                   # KQ deg per deg/s, on a range of 1
    out: -2deq
    source: "reconstructed: the pitch damper's gain KQ on the pitch-rate gyro's -q"
  - name: A_PDM
    kind: summer
    in:
      -2deq: 1              # inverter: +KQ q, 2 V per degree of elevator
    out: 2deq
    source: "reconstructed: the damper's amplifier"
  - name: L_PD
    kind: limiter
    in: 2deq
    lo: -2 x AUTHORITY
    hi: 2 x AUTHORITY
    out: 2deql
    source: "reconstructed: the damper's authority, +-5 deg of elevator"
  - name: ENG_PD
    kind: input
    signal: {constant: 0}
    out: eng_pitch
    source: "reconstructed: the engage switch: 0 V out, +100 V in (settings: dampers)"
  - name: SW_PD
    kind: relay
    ctl: eng_pitch
    a: gnd                  # out: nothing
    b: 2deql                # in: the damper's command
    out: 2ded
    source: "reconstructed: the engage relay; to the elevator actuator (sheet 3.1)"
