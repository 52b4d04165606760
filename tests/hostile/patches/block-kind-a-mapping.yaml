# expect: kind is the name of a kind such as 'summer', not {'summer': 1}
blocks:
  - {name: A1, kind: {summer: 1}, in: {+ref: 1}, out: s}
