# stage: flight
# expect: record_unknown_net.yaml:5: record: no net 'alpha2' on the patch
scenario: x
trim: {mach: 0.9, alt: 30000}
record: [2a, alpha2]
