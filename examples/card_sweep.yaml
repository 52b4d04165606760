sheet: card_sweep
title: "A function card swept by a ramp on its servo"
notes: |
  The servo's shaft follows a ramp from 0 to 100 V over 10 s (shaft scale
  40 V per Mach: M 0 to 2.5).  A 13-tap card with the report's Mach taps
  and fractions f = sin(M) / 1.2 at the taps (to 5 places), excited by the reference.
  Answer: 100 f(M), exact at each tap and linear between.
nets:
  40M:  {quantity: Mach number, unit: "1", scale: 40}
  out:  {quantity: card output, unit: V, scale: 1}
blocks:
  - {name: RAMP, kind: input, signal: {ramp: {t0: 0, t1: 10, v0: 0, v1: 100}}, out: cmd}
  - {name: SV1, kind: servo, in: {cmd: 1}, out: 40M, source: "ideal follower"}
  - name: C1
    kind: card
    servo: SV1
    exc: +ref
    out: out
    taps:   [0, .5, .7, .9, 1.0, 1.05, 1.10, 1.15, 1.20, 1.40, 1.70, 2.00, 2.50]
    values: [0.0, 0.39952, 0.53685, 0.65277, 0.70123, 0.72285, 0.74267, 0.76064, 0.7767, 0.82121, 0.82639, 0.75775, 0.49873]
