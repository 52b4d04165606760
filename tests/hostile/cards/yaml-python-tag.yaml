# expect: python/object/apply:os.system
card_set: mine
cards:
  - !!python/object/apply:os.system [true]
