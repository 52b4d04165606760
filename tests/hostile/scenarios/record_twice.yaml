# expect: record_twice.yaml:4: record: '2q' is named twice
scenario: x
trim: {mach: 0.9, alt: 30000}
record: [2q, 2a, 2q]
