sheet: "3.19"
title: "Rate of turn and compass heading"
notes: |
  psi, the heading, is the integral of psi' (sheet 3.18); the rate of turn is psi'.
  Heading is carried at 0.5 V per degree: +-180 degrees from the start.

nets:                       # the scale is read from the name
  psi/2: {quantity: psi, unit: deg}

blocks:
  - name: I_PS
    kind: integrator
    in:
      -psid/2: 1            # -psi'/2 into psi/2
    out: psi/2
    ic: 0
    source: "psi = integral of psi'"
