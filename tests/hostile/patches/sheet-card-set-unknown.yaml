# an unknown card set once escaped check and run as a traceback
# expect: card_set: card set 'cg31' not found
card_set: cg31
blocks: []
