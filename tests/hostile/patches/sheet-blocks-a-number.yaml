# 0 once read as no blocks at all
# expect: 'blocks' must be a list
blocks: 0
