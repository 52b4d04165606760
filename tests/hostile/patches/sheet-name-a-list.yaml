# expect: sheet is the sheet's number or name, such as '3.4'
sheet: [3, 4]
blocks: []
