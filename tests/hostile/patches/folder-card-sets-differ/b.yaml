card_set: cg31
blocks: []
