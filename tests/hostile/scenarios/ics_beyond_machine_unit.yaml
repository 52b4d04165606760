# stage: flight
# expect: ics_beyond_machine_unit.yaml:6: ics: theta: theta = 60 deg is +120 V on I_TH's net 2th
# expect: beyond the machine's ±100 V, ±50 deg
scenario: x
trim: {mach: 0.9, alt: 30000}
ics: {theta: 60}
