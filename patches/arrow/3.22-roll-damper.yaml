sheet: "3.22"
title: "Fixed gain roll damper"
notes: |
  The report keeps the title and the drawing's title block ("C-105 ROLL DAMPER",
  Aug 30/57, 483-3) and nothing of the circuit (the yaw-rate gyro and rudder gains
  printed after that title block are the yaw damper's: sheet 3.23).
  The damper (reconstructed): a roll-rate gyro's p, through the gain pot P_KP, as an
  aileron command added to the pilot's by the aileron actuator (sheet 3.3):
    da_damper = clamp(KP p, -+5 deg),  KP = 0.35 deg of aileron per deg/s,
  positive because positive aileron rolls left (card 43).  KP is chosen to hold the
  roll time constant at 0.5 s or less over the envelope points of the targets: the
  airframe's is 0.36-0.97 s (0.97 s at M 0.3/5,000 ft, where the aileron is weakest: 0.31 s
  with the dampers); where the roll couples into the Dutch roll (M 2.5/60,000 ft) the
  coupled pair decays with a time constant of 0.45 s (0.48 s with KP = 0.3, hence 0.35).
  The authority (+-5 deg, reconstructed) stays clear of the doublets of the scenarios
  (under 4 deg asked).
  ENG_RD is the engage switch: 0 V out (the aileron is the pilot's, bit for bit),
  +100 V in.

constants:
  KP: 0.35                  # deg of aileron per deg/s of p (reconstructed)
  AUTHORITY: 5              # deg (reconstructed)

nets:                       # scale: only where the name carries none
  eng_roll:  {quantity: roll engage, unit: V, scale: 1}
  -kp/4:     {quantity: da roll damper demand, unit: deg}
  2dap0:     {quantity: da roll damper demand, unit: deg}
  2dal:      {quantity: da roll damper limited, unit: deg}

blocks:
  - name: P_KP
    kind: pot
    in: -p/4                # -p/4 from sheet 3.18
    k: KP                   # KP deg per deg/s, on a range of 1
    out: -kp/4
    source: "reconstructed: the roll damper's gain KP on the roll-rate gyro's -p"
  - name: A_RD0
    kind: summer
    in:
      -kp/4: 8              # KP p/4 into 2 da: 2 x 4
    out: 2dap0
    source: "reconstructed: the damper's amplifier, +KP p at 2 V per degree of aileron"
  - name: L_RD
    kind: limiter
    in: 2dap0
    lo: -2 x AUTHORITY
    hi: 2 x AUTHORITY
    out: 2dal
    source: "reconstructed: the damper's authority, +-5 deg of aileron"
  - name: ENG_RD
    kind: input
    signal: {constant: 0}
    out: eng_roll
    source: "reconstructed: the engage switch: 0 V out, +100 V in (settings: dampers)"
  - name: SW_RD
    kind: relay
    ctl: eng_roll
    a: gnd                  # out: nothing
    b: 2dal                 # in: the damper's command
    out: 2dad
    source: "reconstructed: the engage relay; to the aileron actuator (sheet 3.3)"
