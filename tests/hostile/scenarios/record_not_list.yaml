# expect: record_not_list.yaml:4: record: a list of net names, e.g. [2a, 2q, h/800], not '2a'
scenario: x
trim: {mach: 0.9, alt: 30000}
record: 2a
