sheet: "3.18"
title: "Euler angle resolution: theta, phi, psi"
notes: |
  theta' = q cos phi - r sin phi,  psi' = (q sin phi + r cos phi)/cos theta,
  phi' = p + psi' sin theta.  Servos follow theta and phi; resolvers on them give
  100 sin theta, 100 cos theta, and (the theta resolver's cosine turned through phi)
  100 cos theta cos phi and 100 cos theta sin phi for the gravity terms; a resolver
  on phi turns (q, r) into theta' and q sin phi + r cos phi; a division loop by
  cos theta gives psi'.  All reconstructed: the report's circuit (sheet 3.18) is lost.

nets:                       # scale: only where the name carries none
  2th:      {quantity: theta, unit: deg}
  th_shaft: {quantity: theta, unit: deg, scale: 2}
  100cos:   {quantity: cos theta, unit: "1"}
  100sin:   {quantity: sin theta, unit: "1"}
  phi/2:    {quantity: phi, unit: deg}
  ph_shaft: {quantity: phi, unit: deg, scale: 0.5}
  100ctcp:  {quantity: cos theta cos phi, unit: "1"}
  100ctsp:  {quantity: cos theta sin phi, unit: "1"}
  -2r:      {quantity: r, unit: deg/s}
  -2thd:    {quantity: thetadot, unit: deg/s}
  -2w:      {quantity: q sin phi + r cos phi, unit: deg/s}
  pz:       {quantity: cos theta psidot/2, unit: V, scale: 1}
  psid/2:   {quantity: psidot, unit: deg/s}
  -psid/2:  {quantity: psidot, unit: deg/s}
  -psin/2:  {quantity: psidot sin theta, unit: deg/s}
  -p/4:     {quantity: p, unit: deg/s}

blocks:
  - name: I_TH
    kind: integrator
    in:
      -2thd: 1              # -2 theta' into 2 theta
    out: 2th
    ic: 0
    source: "theta' = q cos phi - r sin phi"
  - name: A_MP
    kind: summer
    in:
      p/4: 1                # inverter
    out: -p/4
    source: "reconstructed: inverter"
  - name: A_2R
    kind: summer
    in:
      r: 2                  # r into -2 r
    out: -2r
    source: "reconstructed: -2r for the phi resolver"
  - name: I_PH
    kind: integrator
    in:
      -p/4: 2               # p, into phi/2
      -psin/2: 1            # psi' sin theta
    out: phi/2
    ic: 0
    source: "phi' = p + psi' sin theta"

  # the phi servo and its resolvers
  - name: PH
    kind: servo
    in:
      phi/2: 1              # phi
    out: ph_shaft
    source: "reconstructed: phi servo"
  - name: RES_G
    kind: resolver
    servo: PH
    x: 100cos
    cos: 100ctcp
    sin: 100ctsp
    deg_per_volt: 2         # the phi/2 shaft
    source: "reconstructed: 100 cos theta turned through phi"
  - name: RES_QR
    kind: resolver
    servo: PH
    x: -2q
    y: -2r
    cos: -2thd
    sin: -2w
    deg_per_volt: 2         # the phi/2 shaft
    source: "reconstructed: (q, r) turned through phi"

  # psi' = (q sin phi + r cos phi)/cos theta by division
  - name: M_PZ
    kind: multiplier
    x: 100cos
    y: psid/2
    out: pz                 # 100 cos theta times psi'/2, over 100
    source: "reconstructed: division by cos theta"
  - name: HG_PS
    kind: highgain
    in:
      -2w: 0.25             # q sin phi + r cos phi, at 0.5 V per deg/s
      pz: 1                 # cos theta psi'/2
    out: psid/2
    source: "psi' = (q sin phi + r cos phi)/cos theta"
  - name: A_PSD
    kind: summer
    in:
      psid/2: 1             # inverter
    out: -psid/2
    source: "reconstructed: inverter"
  - name: M_PSIN
    kind: multiplier
    x: -psid/2
    y: 100sin
    out: -psin/2            # -psi'/2 times 100 sin theta, over 100
    source: "psi' sin theta"

  # the theta servo and its resolver
  - name: TH
    kind: servo
    in:
      2th: 1                # theta
    out: th_shaft
    source: "reconstructed: theta servo"
  - name: RES_TH
    kind: resolver
    servo: TH
    x: +ref
    cos: 100cos
    sin: 100sin
    deg_per_volt: 0.5       # the 2 theta shaft
    source: "reconstructed: resolver on the theta shaft (2 V per degree)"
