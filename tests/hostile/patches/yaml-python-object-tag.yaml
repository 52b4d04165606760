# expect: python/object/apply:os.system
blocks:
  - !!python/object/apply:os.system ["echo pwned"]
