# expect: mach_taps must be 13 increasing numbers
card_set: mine
mach_taps: [0, .5, .7, .9, 1, 1.05, 1.1, 1.15, 1.2, 1.4, 1.7, 2.5, 2]
cards:
  - number: 1
    name: x
    ascii: x
    tap_kind: mach
    scale: "0.5"
    printed: [".1", ".2", ".3", ".4", ".5", ".6", ".7", ".8", ".9", ".95", ".97", ".98", ".99"]
