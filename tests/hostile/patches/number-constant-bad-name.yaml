# expect: constant 2K: a constant's name is a letter or _
constants: {2K: 2}
blocks: []
