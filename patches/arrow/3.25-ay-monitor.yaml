sheet: "3.25"
title: "Ay monitor: the lateral load factor and its warning lamp"
notes: |
  The report keeps the title and the drawing's title block ("C-105 Ay MONITOR",
  K. H. Brown, Jan 14/58: with the rate-of-turn drawing of sheet 3.19 and the B-1 rig
  instrument circuit of sheet 3.20, January 1958's instrument work).
  n_y, the lateral load factor at the c.g., is the side force over the weight:
  n_y = Y/W, W = 55,000 lb (sheet 1).  On Y/10,000 (sheet 3.3) 1 V is 10,000 lb, so
  1 g lateral is 5.5 V; 10 ny, 10 V per g, is Y/10,000 times 10/5.5.  No gravity term:
  an accelerometer does not sense it.  It feeds the yaw dampers' accelerometer
  (sheet 3.23), the slip ball (sheet 3.20) and the monitor.
  The monitor (reconstructed: the report gives no threshold): a relay on |n_y| with
  hysteresis lights the lamp net ay_lamp (+100 V) above 0.3 g and puts it out below
  0.2 g: well above the 0.15 g the rudder doublets of the scenarios reach past M 2 with
  the dampers in, and below what a pilot would hold for long.  A lamp for a hard-over
  rudder or a yaw damper running away.  |n_y| is made of two zero-bias diodes (the
  negative halves of n_y and of -n_y) and a summer, the relay's coil being
  |10 ny| - 2.5 V with a dead band of 1 V.

constants:
  W: 55000                  # lb (sheet 1)
  LAMP_ON: 3                     # V: 0.3 g at 10 V per g
  LAMP_OFF: 2                    # V: 0.2 g

nets:                       # scale: only where the name carries none
  -10ny:      {quantity: ny, unit: g}
  10ny:       {quantity: ny, unit: g}
  nyn:        {quantity: ny negative half, unit: g, scale: 10}
  nyp:        {quantity: ny positive half, unit: g, scale: -10}
  ay_coil:    {quantity: ny magnitude over its threshold, unit: g, scale: 10}
  ay_lamp:    {quantity: Ay lamp, unit: V, scale: 1}

blocks:
  - name: A_NY
    kind: summer
    in:
      Y/10000: 10 x 10000/W # n_y = Y/W at 10 V per g: 1 g is 5.5 V on Y/10,000
    out: -10ny
    source: "n_y = Y/W: 1 g lateral is 5.5 V on Y/10,000 (sheet 1's W)"
  - name: A_NYP
    kind: summer
    in:
      -10ny: 1              # inverter
    out: 10ny
    source: "reconstructed: inverter"
  - name: D_NYN
    kind: diode
    in: 10ny
    forward: 0              # passes n_y < 0
    out: nyn
    source: "reconstructed: zero-bias diode, the negative half of n_y"
  - name: D_NYP
    kind: diode
    in: -10ny
    forward: 0              # passes n_y > 0, as -n_y < 0
    out: nyp
    source: "reconstructed: zero-bias diode, the positive half of n_y (negative)"
  - name: A_AY
    kind: summer
    in:
      nyn: 1                # -|n_y| is the sum of the two negative halves
      nyp: 1
      +ref: (LAMP_ON + LAMP_OFF)/2/100  # less the threshold's middle, 2.5 V
    out: ay_coil
    source: "reconstructed: the relay's coil, |10 ny| - 2.5 V"
  - name: R_AY
    kind: relay
    ctl: ay_coil
    a: gnd                  # lamp out
    b: +ref                 # lamp lit
    hysteresis: LAMP_ON - LAMP_OFF    # pulls in at 3 V (0.3 g), drops out at 2 V (0.2 g)
    out: ay_lamp
    source: "reconstructed: the Ay monitor relay, lamp above 0.3 g, out below 0.2 g"
