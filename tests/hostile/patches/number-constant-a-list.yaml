# expect: constant K: must be a number or an expression, not [1, 2]
constants: {K: [1, 2]}
blocks: []
