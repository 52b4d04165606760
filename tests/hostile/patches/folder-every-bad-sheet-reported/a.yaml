# only the first unreadable sheet was once reported
# expect: a.yaml:7: YAML: while parsing a flow node: did not find expected node content
# expect: b.yaml:1: a sheet is a mapping
# expect: c.yaml:2: P1: k = -1 is outside [0, 1]
# expect: d.yaml:1: net x: scale must be finite, not nan
blocks: [
