# expect: record_number.yaml:4: record: 100 is a number; a net's name is text (quote it: '100')
scenario: x
trim: {mach: 0.9, alt: 30000}
record: [2a, 100]
