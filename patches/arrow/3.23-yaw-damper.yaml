sheet: "3.23"
title: "Fixed gain yaw damper: the rudder's command from the yaw-rate gyro, lateral acceleration and aileron"
notes: |
  The report keeps, on the drawings of Aug 30 1957 (the last traced by D. J. Foster,
  "Rudder Control Circuit / Rudder Surface"), the yaw-rate gyro "(INCLINATION 3.5 deg
  DOWN)" and four rudder gains, each a range times a pot:
    dr_A = 100 K11,  dr_T = 10 K12,  dr_da = 1.0 K13,  dr_daq = 10/2.5 K14.
  Read here (reconstruction) as: A the lateral acceleration n_y (sheet 3.25), deg of
  rudder per g; T the yaw rate, deg per deg/s, from the inclined gyro of sheet 3.6,
  washed out; da an aileron-to-rudder interconnect, deg per deg; daq the aileron times
  alpha (the aileron's yawing moment has an alpha term, card 34), deg per (deg x rad).
  The report gives no pot setting, sign, washout, lag or authority; all are
  reconstructed here:
    dr_damper = clamp(G (100 K11 ny' + 10 K12 W r_g) - 1.0 K13 da + 4 K14 (alpha/57.3) da, -+5 deg)
  with G = 1 (this sheet; 3.24 schedules it), r_g = r cos 3.5 - p sin 3.5, W the washout
  s TW/(1 + s TW), ny' the accelerometer's output through a lag TA.
  - K12 = 0.1 (1 deg per deg/s), TW = 2 s: the yaw-rate damping.  A 2 s washout keeps
    steady turns from being fought (a 1 s one halves the damping, 4 s doubles the spiral's
    time constant again); positive, because positive rudder yaws nose left (card 29).
  - K11 = 0.25 (25 deg per g): the Dutch roll's stiffness.  Past M 2 the airframe's
    directional stability all but goes (Cn_beta, card 27, falls from 0.030 at M 0.9 to
    0.005 at M 2.5, and the Dutch roll diverges at M 2.0/50,000 ft and splits into
    divergences at M 2.2); the sideslip's side force, fed to the rudder, stands in for it.
    The sign: positive sideslip gives negative n_y and so negative rudder, nose right.
  - TA = 0.05 s: the accelerometer's own lag.  It is also what the machine needs here:
    the rudder makes side force and so n_y, so without a state between them the rudder's
    command would depend on itself, an algebraic loop.
  - K13 = 0.249, K14 = 0.259: the interconnect that cancels the aileron's own yawing
    moment at M 0.9, 30,000 ft: -(Cn_da,R F_a)/(Cn_dr,R F_r) = 0.249 with cards 32, 29 and
    F_a = 1 - f23 g23, F_r = 1 - f22 g22 (cards 35, 73; 31, 72), and its alpha term from
    cards 34 and 30 the same way (4 K14 = 1.035).  The rudder moves against the aileron.
  - Authority +-5 deg: several times what the doublets of the scenarios ask (under 3 deg).
  Each term's pot carries the printed range on its amplifier's input resistor.  The sum,
  limited, is engaged by ENG_YD (this damper) or ENG_VY (3.24's): two relays in cascade,
  either switch in passes it; both out, ground: the rudder is the pilot's, bit for bit.

constants:
  DEG: 57.3                 # degrees per radian, as the report takes them
  K11: 0.25                 # lateral acceleration pot (range 100 deg per g)
  K12: 0.1                  # yaw-rate pot (range 10 deg per deg/s)
  K13: 0.249                # aileron interconnect pot (range 1.0)
  K14: 0.259                # aileron x alpha pot (range 10/2.5)
  TW: 2                     # s, the washout (reconstructed)
  TA: 0.05                  # s, the accelerometer's lag (reconstructed)
  AUTHORITY: 5              # deg (reconstructed)

nets:                       # scale: only where the name carries none
  eng_yaw:     {quantity: yaw engage, unit: V, scale: 1}
  -rl:         {quantity: gyro lag, unit: deg/s}
  -rw:         {quantity: washed-out yaw rate, unit: deg/s}
  -k12w:       {quantity: washed-out yaw rate K12, unit: deg/s}
  -10nyl:      {quantity: ny lag, unit: g}
  -10k11n:     {quantity: ny lag K11, unit: g}
  2drf:        {quantity: yaw feedback, unit: deg}
  -2drf:       {quantity: yaw feedback, unit: deg}
  -2drg:       {quantity: yaw feedback scheduled, unit: deg}
  -4ada/57.3:  {quantity: alpha da, unit: deg^2}
  k14ad:       {quantity: alpha da K14, unit: deg^2, scale: -0.0698080279}   # = -4/DEG
  k13da:       {quantity: da surface K13, unit: deg, scale: 2}
  2drdu:       {quantity: yaw damper sum, unit: deg}
  2drdl:       {quantity: yaw damper limited, unit: deg}
  2dryv:       {quantity: yaw damper variable engaged, unit: deg}
  2drd:        {quantity: dr damper, unit: deg}          # the yaw dampers' command, to sheet 3.16

blocks:
  # the gyro's yaw rate washed out: W = r_g - lag, lag' = (r_g - lag)/TW
  - name: I_WO
    kind: integrator
    in:
      rg: 1/TW              # the gyro, sheet 3.6
      -rl: 1/TW             # less the lag itself
    out: -rl
    ic: 0
    source: "reconstructed: the washout's lag, TW = 2 s"
  - name: A_WO
    kind: summer
    in:
      rg: 1                 # the gyro's yaw rate
      -rl: 1                # less its lag
    out: -rw
    source: "reconstructed: the washed-out yaw rate"
  - name: P_K12
    kind: pot
    in: -rw
    k: K12
    out: -k12w
    source: "sheet 3.23: dr_T = 10 K12 (K12 reconstructed)"

  # the lateral accelerometer, lagged
  - name: I_NYL
    kind: integrator
    in:
      10ny: 1/TA            # n_y, sheet 3.25
      -10nyl: 1/TA          # less the lag itself
    out: -10nyl
    ic: 0
    source: "reconstructed: the accelerometer's lag, TA = 0.05 s"
  - name: P_K11
    kind: pot
    in: -10nyl
    k: K11
    out: -10k11n
    source: "sheet 3.23: dr_A = 100 K11 (K11 reconstructed)"

  # the feedback: 100 K11 ny' + 10 K12 W, 2 V per degree of rudder
  - name: A_YF
    kind: summer
    in:
      -10k11n: 20             # 100 K11 ny': 2 x 100 per g over the 10 V per g
      -k12w: 20             # 10 K12 W: 2 x 10
    out: 2drf
    source: "sheet 3.23: the ranges 100 (K11) and 10 (K12) on the input resistors"
  - name: A_YFN
    kind: summer
    in:
      2drf: 1               # inverter: the fixed gain, G of 1
    out: -2drf
    source: "reconstructed: inverter, the fixed-gain path"
  - name: SW_VG
    kind: relay
    ctl: eng_yawvar         # sheet 3.24's switch
    a: -2drf                # out: the fixed gain
    b: -2drv                # in: the scheduled gain (sheet 3.24)
    out: -2drg
    source: "reconstructed: the variable-gain damper (3.24) takes the feedback's gain over"

  # the aileron interconnect: -1.0 K13 da + 4 K14 (alpha/57.3) da
  - name: P_K13
    kind: pot
    in: 2da
    k: K13
    out: k13da
    source: "sheet 3.23: dr_da = 1.0 K13 (K13 reconstructed)"
  - name: M_AD
    kind: multiplier
    x: -2a
    y: 2da
    k: 100/DEG              # -2 alpha times 2 da, times 100/(57.3 x 100): -4 alpha da/57.3
    out: -4ada/57.3
    source: "reconstructed: alpha times the aileron, for dr_daq"
  - name: P_K14
    kind: pot
    in: -4ada/57.3
    k: K14
    out: k14ad
    source: "sheet 3.23: dr_daq = 10/2.5 K14 (K14 reconstructed)"

  # the damper's sum, authority and engage relays
  - name: A_YD
    kind: summer
    in:
      -2drg: 1              # G (100 K11 ny' + 10 K12 W)
      k13da: 1              # -1.0 K13 da
      k14ad: 2              # +4 K14 (alpha/57.3) da: 2 V per degree, the range 4 in the multiplier's scale
    out: 2drdu
    source: "sheet 3.23: the yaw damper's sum"
  - name: L_YD
    kind: limiter
    in: 2drdu
    lo: -2 x AUTHORITY
    hi: 2 x AUTHORITY
    out: 2drdl
    source: "reconstructed: the damper's authority, +-5 deg of rudder"
  - name: ENG_YD
    kind: input
    signal: {constant: 0}
    out: eng_yaw
    source: "reconstructed: the engage switch: 0 V out, +100 V in (settings: dampers)"
  - name: SW_YV
    kind: relay
    ctl: eng_yawvar         # sheet 3.24's switch in ...
    a: gnd
    b: 2drdl
    out: 2dryv
    source: "reconstructed: the engage relays in cascade: the variable-gain damper's switch ..."
  - name: SW_YD
    kind: relay
    ctl: eng_yaw            # ... or this damper's
    a: 2dryv
    b: 2drdl
    out: 2drd
    source: "reconstructed: ... or the fixed-gain damper's: to the rudder circuit (sheet 3.16)"
