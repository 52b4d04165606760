# stage: flight
# problems: 3
# expect: flight_many_problems.yaml:8: ics: p: p = 500 deg/s
# expect: flight_many_problems.yaml:10: inputs: de: the elevator would reach
# expect: flight_many_problems.yaml:11: record: no net 'q' on the patch
scenario: x
trim: {mach: 0.9, alt: 30000}
ics: {p: 500}
inputs:
  de: {pulse: {t: 1, width: 1, v: -80}}
record: [q]
