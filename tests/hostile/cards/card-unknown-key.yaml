# expect: card 1: unknown key(s) ['colour']
card_set: mine
cards:
  - number: 1
    name: x
    ascii: x
    tap_kind: mach
    scale: "0.5"
    printed: [".1", ".2", ".3", ".4", ".5", ".6", ".7", ".8", ".9", ".95", ".97", ".98", ".99"]
    colour: red
