# stage: flight
# expect: elevator_million_degrees.yaml:7: inputs: de: the elevator would reach +1e+06 deg
# expect: its travel is -50 to +50 deg
scenario: x
trim: {mach: 0.9, alt: 30000}
inputs:
  de: {step: {t: 1, v: 1e6}}
