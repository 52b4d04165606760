sheet: "3.7"
title: "Altitude equation: h'"
notes: |
  h' = V (sin theta - (alpha/57.3) cos theta cos phi - (beta/57.3) cos theta sin phi)
  (sheet 3.7: -U{alpha cos theta cos phi + beta cos theta sin phi - sin theta}).
nets:
  -Vsin/10:  {quantity: V sin theta, unit: ft/s, scale: -0.1}
  -Vacos/250: {quantity: V alpha cos theta, unit: ft/s deg, scale: -0.004}
  Vacos/250: {quantity: V alpha cos theta cos phi, unit: ft/s deg, scale: 0.004}
  -Vb/250:   {quantity: V beta, unit: ft/s deg, scale: -0.004}
  -Vbcs/250: {quantity: V beta cos theta sin phi, unit: ft/s deg, scale: -0.004}
  Vbcs/250:  {quantity: V beta cos theta sin phi, unit: ft/s deg, scale: 0.004}
blocks:
  - {name: M_VS, kind: multiplier, x: -V/50, y: 100sin, k: 5, out: -Vsin/10, source: "V sin theta"}
  - {name: M_VAC, kind: multiplier, x: -Va/250, y: 100ctcp, out: -Vacos/250, source: "V alpha cos theta"}
  - {name: A_VAC, kind: summer, in: {-Vacos/250: 1}, out: Vacos/250, source: "reconstructed: inverter"}
  - {name: M_VB, kind: multiplier, x: -V/50, y: 2b, k: 10, out: -Vb/250, source: "V beta"}
  - {name: M_VBC, kind: multiplier, x: -Vb/250, y: 100ctsp, out: -Vbcs/250, source: "V beta cos theta sin phi"}
  - {name: A_VBC, kind: summer, in: {-Vbcs/250: 1}, out: Vbcs/250, source: "reconstructed: inverter"}
  - {name: I_H, kind: integrator, in: {-Vsin/10: 0.0125, Vacos/250: 0.005453752, Vbcs/250: 0.005453752}, out: h/800, ic: 37.5,
     source: "h = integral of h'; 0.0125 = 10/800, 0.0054538 = 250/(800 x 57.3)"}
