# expect: 'blocks' must be a list
blocks: !!set {A1, A2}
