# a sheet that cannot be read may drive anything: what it might drive is not called unknown
# expect: a.yaml:7: YAML: while parsing a flow mapping: did not find expected ',' or '}'
# expect: b.yaml:3: P1: k = 2 is outside [0, 1]
# not: unknown net 's'
blocks:
  - {name: A1, kind: summer, in: {+ref: 1}, out: s
