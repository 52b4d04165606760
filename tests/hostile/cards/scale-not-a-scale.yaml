# expect: scale: 'ten' is not a scale factor
card_set: mine
cards:
  - number: 1
    name: x
    ascii: x
    tap_kind: mach
    scale: ten
    printed: [".1", ".2", ".3", ".4", ".5", ".6", ".7", ".8", ".9", ".95", ".97", ".98", ".99"]
