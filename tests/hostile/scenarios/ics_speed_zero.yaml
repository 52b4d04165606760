# expect: ics_speed_zero.yaml:4: ics: V: the airspeed must be > 0 ft/s, not 0
scenario: x
trim: {mach: 0.9, alt: 30000}
ics: {V: 0}
