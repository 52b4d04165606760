scenario: "2 degree rudder doublet at M 2.0, 50,000 ft, the dampers in"
patch: ../patches/arrow
trim: {mach: 2.0, alt: 50000}
inputs:
  dr: {doublet: {t: 1.0, width: 1.0, v: 2.0}}     # deg
t_end: 30
dampers: all                                      # the aircraft as it flew; with none it diverges
record: [2b, p/4, r, phi/2, 2drd, 2dr, 2dad,      # the states, the yaw damper, the rudder, the roll damper
         cas/10, machmeter, altimeter, vsi, pitch_attitude, bank_attitude, heading, turn_rate,
         g_meter, slip, sideslip, ay_lamp]        # the instrument lines: arrow-analog panel can draw them
