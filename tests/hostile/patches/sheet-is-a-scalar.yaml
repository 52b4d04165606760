# expect: a sheet is a mapping with 'nets' and 'blocks'
just some words
