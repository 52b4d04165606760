# a kind given as a list once raised TypeError
# expect: kind is the name of a kind such as 'summer', not ['summer']
blocks:
  - {name: A1, kind: [summer], in: {+ref: 1}, out: s}
