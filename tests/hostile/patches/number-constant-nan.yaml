# expect: constant K: must be finite, not nan
constants: {K: .nan}
blocks: []
