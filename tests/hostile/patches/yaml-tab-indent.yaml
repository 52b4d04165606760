# expect: YAML: 
blocks:
	- {name: A1, kind: summer, in: {+ref: 1}, out: s}
