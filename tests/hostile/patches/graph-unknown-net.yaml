# expect: A1: input in reads unknown net 'sx' (did you mean 's'?)
blocks:
  - {name: A1, kind: summer, in: {sx: 1}, out: s}
