# expect: not valid YAML: line 5: while parsing a flow mapping: did not find expected ',' or '}'
card_set: mine
cards:
  - {number: 1, name: x
