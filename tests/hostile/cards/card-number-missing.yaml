# expect: cards[0]: number: must be a positive integer, got None
card_set: mine
cards:
  - {name: x, tap_kind: blank}
