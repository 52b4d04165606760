# expect: card_set 'cg31' differs from 'cg29' of another sheet
card_set: cg29
blocks: []
