# expect: card_set must be a plain name like 'cg29'
card_set: ../cards/cg29
blocks: []
