# expect: must be a mapping with a 'cards' list
- 1
- 2
