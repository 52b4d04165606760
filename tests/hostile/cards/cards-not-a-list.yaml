# expect: cards: must be a non-empty list of cards
card_set: mine
cards: {1: x}
