# expect: a recursive structure
card_set: mine
cards: &c
  - *c
