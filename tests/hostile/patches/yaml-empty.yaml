# expect: empty sheet
# a sheet with nothing in it
