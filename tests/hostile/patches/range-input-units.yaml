# expect: units must be volts or eng, not 'furlongs'
blocks:
  - {name: U1, kind: input, signal: {constant: 1}, units: furlongs, out: u}
