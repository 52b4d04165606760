sheet: "3.6"
title: "Yaw equation: r'"
notes: |
  r' = (Ixz/Iz) p' + ((Ix - Iy)/Iz) pq/57.3 + 57.3 N/Iz   (sheet 1; solved with p', see sheet 3.5).
  Cn = (CnbR + Cnba alpha) beta + (CnrR + alpha Cnra)(1 - f22 g22) dr
       + (CnaR + alpha Cnaa)(1 - f23 g23) da + Cnp pb/2V + Cnr rb/2V   (sheet 1)
  from cards 27-32, 34, 36, 37, 72, 91, and the fin's elastic load on card 44's arm.
  The alpha terms of cards 30 and 34 are multiplied by alpha after their amplifiers
  (their outputs "-57.3 r'/20 alpha", "57.3 r'/2x10").  Load resistors set exactly
  (1.79775, 0.49938, 1.99750, 4.99376, 5.00111, 3.99952 for 1.8, 0.5, 2.0, 5.0, 5.0, 4.0).
  The rudder: the pilot's command 2 drp goes to the rudder circuit of sheet 3.16 (with
  the yaw dampers' command, the travel limit and the actuator), whose output is the
  surface 2 dr the cards read.
  "GYRO CKT." (this sheet's drawing, R. A. Irwin, 21 Nov 1957): the yaw-rate gyro of
  the yaw dampers (sheet 3.23's drawing: "YAW RATE GYRO (INCLINATION 3.5 deg DOWN)").
  Inclined 3.5 deg nose down in the plane of symmetry, it senses the rate about its
  own axis, r cos 3.5 - p sin 3.5 (reconstructed sense: the stability-axis yaw rate at
  3.5 deg of alpha, so that the damper does not fight a coordinated roll at cruise).

# A card's load resistor is R = (card scale) x (volts per unit of its input) /
# (volts per unit of the amplifier's output).  Into r'/10 the aerodynamic moment
# gives 0.1 K_YAW V per unit Cn M^2 P/P0 (per radian; the inputs are in degrees) and
# 0.1 K_YAW_DAMP V per unit of a damping card's M Cn (a rho/a0 rho0) r or p, with the
# constants as the sheet prints them.  A gain that is not a short decimal stays a
# ten-figure literal (the patch as it has always run); its comment gives the exact
# value it stands for.
constants:
  DEG: 57.3                 # degrees per radian, as the report takes them
  IX: 75200                 # slug ft^2 (sheet 1)
  IY: 389000
  IZ: 453000
  IXZ: 11200
  K_YAW: 200.25             # S P0 gamma b / 2 Iz, as the sheet prints it
  K_YAW_DAMP: 4.485         # S b^2 a0 rho0 / 4 Iz, as the sheet prints it
  K1: IXZ/IX                # k1
  K2: IXZ/IZ                # k2
  D: 1 - K1 x K2            # p' and r' solved together: 1 - k1 k2

nets:                       # scale: only where the name carries none (card wipers need no line)
  2drp:       {quantity: dr, unit: deg}                 # the pilot's rudder command
  2dr:        {quantity: dr surface, unit: deg}         # the rudder surface (sheet 3.16)
  rg:         {quantity: gyro yaw rate, unit: deg/s, scale: 1}
  r:          {quantity: r, unit: deg/s, scale: 1}
  -2drg22MPP: {quantity: dr g22 M^2 P/P0, unit: deg}
  -2drMPPe:   {quantity: dr (1 - f22 g22) M^2 P/P0, unit: deg}
  c30amp:     {quantity: Cndra dr M^2 P/P0, unit: deg, scale: 10}
  m30:        {quantity: Cndra alpha dr M^2 P/P0, unit: deg^2, scale: 0.2}
  c34amp:     {quantity: Cnaa da M^2 P/P0, unit: deg, scale: 10}
  m34:        {quantity: Cnaa alpha da M^2 P/P0, unit: deg^2, scale: 0.2}
  c91:        {quantity: a rho/a0 rho0 r, unit: deg/s, scale: -1}     # card 91 on -r
  rr:         {quantity: a rho/a0 rho0 r, unit: deg/s, scale: 1}
  -ra/10:     {quantity: aerodynamic r', unit: deg/s^2}
  rdot/10:    {quantity: rdot, unit: deg/s^2}
  -rdot/10:   {quantity: rdot, unit: deg/s^2}

blocks:
  - name: DR
    kind: input
    signal: {constant: 0}
    out: 2drp
    source: "the pilot's rudder, 2 V per degree (to the rudder circuit, sheet 3.16)"

  # GYRO CKT.: the yaw-rate gyro, inclined 3.5 deg nose down
  - name: A_RG
    kind: summer
    in:
      -r: 0.9981347984      # r cos 3.5 deg: cos(3.5 deg) to ten figures
      p/4: 0.2441941581     # -p sin 3.5 deg, from p/4: 4 sin(3.5 deg) to ten figures
    out: rg
    source: "sheet 3.6 GYRO CKT. and sheet 3.23's YAW RATE GYRO (INCLINATION 3.5 deg DOWN): r cos 3.5 - p sin 3.5"

  # the cards of Cn and their excitations
  - name: C27
    kind: card
    card: 27
    servo: MACH
    exc: 2bMPP
    out: c27
    source: "card 27: CnbetaR"
  - name: C28
    kind: card
    card: 28
    servo: MACH
    exc: 5abMPP/57.3
    out: c28
    source: "card 28: Cnalphabeta (excited by +5 alpha beta M^2 p/57.3 p0: sign reconstructed)"
  - name: C72
    kind: card
    card: 72
    servo: ALT
    exc: 2drMPP
    out: c72
    source: "card 72: g22"
  - name: A_G22
    kind: summer
    in:
      c72: {R: 1.0}         # card 72, g22 (load 1.0 as printed)
    out: -2drg22MPP
    source: "card 72 into card 31's input"
  - name: C31
    kind: card
    card: 31
    servo: MACH
    exc: -2drg22MPP
    out: c31
    source: "card 31: f22"
  - name: A_DRE
    kind: summer
    in:
      2drMPP: 1             # 2 dr M^2P/P0, from sheet 3.10
      c31: 2                # card 31, f22 on -2 dr g22 M^2P/P0: dr f22 g22 M^2P/P0 (scale 0.5)
    out: -2drMPPe
    source: "effective rudder -2 dr (1 - f22 g22) M^2 p/p0 (cards 29, 30)"
  - name: C29
    kind: card
    card: 29
    servo: MACH
    exc: -2drMPPe
    out: c29
    source: "card 29: CndeltarR"
  - name: C30
    kind: card
    card: 30
    servo: MACH
    exc: -2drMPPe
    out: c30
    source: "card 30: Cndeltar alpha"
  - name: A_C30
    kind: summer
    in:
      c30: {R: 5.0}         # card 30, Cndeltar alpha on -2 dr (1 - f22 g22) M^2P/P0 (printed 5.0) = 25.0 x 2/10
    out: c30amp
    source: "card 30 load resistor 5.0"
  - name: M_C30
    kind: multiplier
    x: c30amp
    y: 2a
    out: m30                # 10 Cndra dr M^2P/P0 times 2 alpha, over 100
    source: "times alpha"
  - name: C32
    kind: card
    card: 32
    servo: MACH
    exc: -2daMPPe
    out: c32
    source: "card 32: CndeltaaR"
  - name: C34
    kind: card
    card: 34
    servo: MACH
    exc: -2daMPPe
    out: c34
    source: "card 34: Cnalphadeltaa (scale 10.0 per the errata; input read as the effective aileron)"
  - name: A_C34
    kind: summer
    in:
      c34: {R: 2.0}         # card 34, Cnalphadeltaa on -2 da (1 - f23 g23) M^2P/P0 (printed 2.0) = 10.0 x 2/10
    out: c34amp
    source: "card 34 load resistor 2.0"
  - name: M_C34
    kind: multiplier
    x: c34amp
    y: 2a
    out: m34                # 10 Cnaa da M^2P/P0 times 2 alpha, over 100
    source: "times alpha"
  - name: C91
    kind: card
    card: 91
    servo: ALT
    exc: -r
    out: c91
    source: "card 91: a rho/a0 rho0, input r"
  - name: A_RR
    kind: summer
    in:
      c91: {R: 1.0}         # card 91, a rho/a0 rho0 of r (load 1.0 as printed)
    out: rr
    source: "card 36's input a rho r/a0 rho0 (the table prints -)"
  - name: C36
    kind: card
    card: 36
    servo: MACH
    exc: rr
    out: c36
    source: "card 36: M Cnr"
  - name: C37
    kind: card
    card: 37
    servo: MACH
    exc: pr/4
    out: c37
    source: "card 37: M Cnp"
  - name: C44
    kind: card
    card: 44
    servo: MACH
    exc: ETL/1000
    out: c44
    source: "card 44: elastic tail moment arm"
  - name: A_RA
    kind: summer
    in:                     # R in MOhm, the table's values set exactly
      c27: {R: 1.797752809}   # card 27, CnbetaR on 2 beta M^2P/P0 (printed 1.8) = 18.0 x 2/(0.1 x K_YAW)
      c28: {R: 0.4993757803}  # card 28, Cnalphabeta on 5 alpha beta M^2P/57.3 P0 (printed 0.5) = 2.00 x 5/(0.1 x K_YAW)
      c29: {R: 1.997503121}   # card 29, CndeltarR on -2 dr (1 - f22 g22) M^2P/P0 (printed 2.0) = 20.0 x 2/(0.1 x K_YAW)
      m30: 1.747382199        # card 30's Cndeltar alpha, times alpha = 0.1 x K_YAW/(0.2 x DEG)
      c32: {R: 4.993757803}   # card 32, CndeltaaR on -2 da (1 - f23 g23) M^2P/P0 (printed 5.0) = 50.0 x 2/(0.1 x K_YAW)
      m34: 1.747382199        # card 34's Cnalphadeltaa, times alpha = 0.1 x K_YAW/(0.2 x DEG)
      c36: {R: 5.001114827}   # card 36, M Cnr on a rho r/a0 rho0 (printed 5.0) = 2.243 x 1/(0.1 x K_YAW_DAMP)
      c37: {R: 5.0}           # card 37, M Cnp on a rho p/4 a0 rho0 (printed 5.0) = 8.97 x 0.25/(0.1 x K_YAW_DAMP)
      c44: {R: 3.999523560}   # card 44, the fin's arm on ETL/1,000 (printed 4.0) = 0.05059 x 0.001 x IZ/(0.1 x DEG)
    out: -ra/10
    source: "cards 27-32, 34, 36, 37, 44: the aerodynamic r'/10"

  # r' = [r'aero + k2 p'aero + ((Ix-Iy)/Iz + k1 k2) pq/57.3] / (1 - k1 k2)
  - name: A_RD
    kind: summer
    in:
      -ra/10: 1.003695917       # r'aero/(1 - k1 k2) = 1/D
      -pa/40: 0.09926175952     # k2 p'aero, from sheet 3.5 = K2 x 0.1/0.025/D
      pq/200: 0.2413890167      # ((Ix - Iy)/Iz + k1 k2) pq/57.3 = ((IY - IX)/IZ - K1 x K2) x 0.1/0.005/DEG/D
    out: rdot/10
    source: "r' = [r'aero + k2 p'aero + ((Ix-Iy)/Iz + k1 k2) pq/57.3] / (1 - k1 k2)"
  - name: A_MRD
    kind: summer
    in:
      rdot/10: 1            # inverter
    out: -rdot/10
    source: "reconstructed: inverter"
  - name: I_R
    kind: integrator
    in:
      -rdot/10: 10          # -r'/10 into r: 10 per second
    out: r
    ic: 0
    source: "r = integral of r'"
