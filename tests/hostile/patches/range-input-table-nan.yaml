# expect: table is a list of [t, v] points
blocks:
  - {name: U1, kind: input, signal: {table: [[0, 0], [1, .nan]]}, out: u}
