# expect: a scenario is a mapping
[
scenario: in a list
]
