# stage: flight
# error: NoTrim
# expect: no level-flight trim at M 2.4, 75,000 ft
# expect: thrust
scenario: x
trim: {mach: 2.4, alt: 75000}
