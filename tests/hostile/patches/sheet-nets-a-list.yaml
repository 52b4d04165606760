# expect: 'nets' must be a mapping
nets: [a, b]
blocks: []
