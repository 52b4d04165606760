# one resistor a line: the same net twice is a slip, not two resistors
# expect: duplicate key 'a'
blocks:
  - name: A1
    kind: summer
    in:
      a: {R: 1}
      b: {R: 2}
      a: {R: 4}
    out: s
