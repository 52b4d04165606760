# expect: card_set names a card set, such as 'cg29'
card_set: [cg29]
blocks: []
