# a newline in a name once forged a line of the problem list
# expect: has a character that cannot be printed
# not-line: /etc/passwd:1:
blocks:
  - {name: "A1\n/etc/passwd:1: A9: forged", kind: summer, in: {+ref: 1}, out: s}
