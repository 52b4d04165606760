# expect: record_empty.yaml:4: record: a list of net names, e.g. [2a, 2q, h/800], not a list
scenario: x
trim: {mach: 0.9, alt: 30000}
record: []
