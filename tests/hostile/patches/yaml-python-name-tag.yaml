# expect: python/name:os.system
blocks:
  - {name: A1, kind: !!python/name:os.system '', in: {+ref: 1}, out: s}
