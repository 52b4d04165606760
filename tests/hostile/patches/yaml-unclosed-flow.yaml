# expect: YAML: while parsing a flow sequence: did not find expected ',' or ']'
blocks: [{name: A1, kind: summer, in: {+ref: 1}, out: s}
