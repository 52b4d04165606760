# expect: YAML: expected a single document in the stream: but found another document
blocks: [{name: A1, kind: summer, in: {+ref: 1}, out: s}]
---
blocks: [{name: A2, kind: summer, in: {+ref: 1}, out: t}]
