# Corrections of cards/cg29.yaml. The loader (arrow_analog/cards.py) applies each entry to
# the printed value (tap 0-12) or the printed scale (tap: scale); `printed` must equal the
# string in cg29.yaml, so the two files cannot drift apart. Nothing is corrected without
# evidence; values that look odd but were left as printed are listed in cards/README.md.
#   kind: ocr            a misreading of the print (typical slips: 3/8, 5/6, 0/6, 1/7, sign, point)
#         scale          a damaged scale factor; the decided number is also the card's scale_value
#         reconstruction the print is empty; the value is rebuilt from the report, not invented
#   confidence: certain | strong | moderate   (how sure the used value is, not only that the print is wrong)
- card: 18
  tap: 11
  printed: "=0.675"
  used: "-0.675"
  kind: ocr
  confidence: certain
  evidence: >-
    '=' is the OCR's reading of a minus sign: every other CMq value on sheet 2.2 is negative, the
    neighbours are -0.68 (M 1.70) and -0.670 (M 2.50) and .675 lies between them. Fraction -.1907
    x 2.00 x -0.675 = 0.257, in line with 0.220 and 0.319 at the neighbouring taps (M 1.70, 2.50).
- card: 34
  tap: scale
  printed: "10.0 125"
  used: "10.0"
  kind: scale
  confidence: strong
  evidence: >-
    The print '10.0 125' is not one number. Rule 1: the largest value is .0930 (M 1.20); 10.0
    gives a largest fraction of .930, while 12.5 would give 1.16 and 125 11.6, which no tap can be
    set to. Rule 2: the δr counterpart, card 30 (Cnδrα, output -57.3ṙ/20α), has 25.0/5.0 = gain 5
    into an output of the same scaling as card 34's 57.3ṙ/(2x10); 10.0 with card 34's 2.0 load
    resistor gives the same gain 5 (12.5 would give 6.25). The '125' is read as a stray mark.
- card: 54
  tap: 10
  printed: "-.0160"
  used: "-.0100"
  kind: ocr
  confidence: strong
  evidence: >-
    Rule 1: 93.78 x .0160 = 1.50, impossible for a tap; every other tap of the card is <= .975
    (-.0104 x 93.78). The neighbours are -.0104 (M 1.40) and -.0090 (M 2.00); linear interpolation
    gives -.0097 at M 1.70, and a 6-for-0 slip makes the printed -.0160 of -.0100 (fraction .938).
    That the print is wrong is certain; -.0100 is the likeliest reading (-.0106, a transposition,
    would give .994 and a bump against the trend).
- card: 60
  tap: scale
  printed: ".00630"
  used: "6300"
  kind: scale
  confidence: moderate
  evidence: >-
    Rule 1: the largest value is .000128 per deg² (M .9), so .00630 would set the largest tap at
    8e-7 of the reference, which no card can do; reading the digits 630 as 6300 gives .806 (630
    gives .081, 63,000 gives 8.06 > 1). Rule 2: into the pitch amplifier at the 505 V per unit CM
    of cards 13-17, the input 4δe²/50 (0.08 V per deg²) needs scale/load = 505/0.08 = 6310: 6300
    matches within 0.2 % if the load is 1.0; with the printed 2.0 it gives half, so either the
    load resistor or the amplifier the card feeds is not as printed (not resolved; the load is
    left as printed).
- card: 68
  tap: 1
  printed: ".381"
  used: ".881"
  kind: ocr
  confidence: strong
  evidence: >-
    g9 falls smoothly from 1.00 (sea level) to .759 (10,000 ft) and .647 (15,000 ft); .381 at
    5,000 ft would fall below the 10,000 ft value. .881 (a 3-for-8 slip) gives steps of .119 and
    .122, like the following .112 and .103, and matches g1 .905, g3 .907, g10 .856, g19 .884 at
    5,000 ft.
- card: 1
  tap: 0
  printed: ""
  used: "0"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 1's column on sheet 2.1 is empty. It is the Mach follow-up (scale .4, input -100v, output
    40M), linear: 100 V x .4 x value = 40M requires value = M, and card 33, the same function,
    prints '0' at this tap; fraction .4 x M, 1.000 at M 2.50.
- card: 1
  tap: 1
  printed: ""
  used: "0.5"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 1's column on sheet 2.1 is empty. It is the Mach follow-up (scale .4, input -100v, output
    40M), linear: 100 V x .4 x value = 40M requires value = M, and card 33, the same function,
    prints '0.50' at this tap; fraction .4 x M, 1.000 at M 2.50.
- card: 1
  tap: 2
  printed: ""
  used: "0.7"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 1's column on sheet 2.1 is empty. It is the Mach follow-up (scale .4, input -100v, output
    40M), linear: 100 V x .4 x value = 40M requires value = M, and card 33, the same function,
    prints '0.70' at this tap; fraction .4 x M, 1.000 at M 2.50.
- card: 1
  tap: 3
  printed: ""
  used: "0.9"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 1's column on sheet 2.1 is empty. It is the Mach follow-up (scale .4, input -100v, output
    40M), linear: 100 V x .4 x value = 40M requires value = M, and card 33, the same function,
    prints '0.90' at this tap; fraction .4 x M, 1.000 at M 2.50.
- card: 1
  tap: 4
  printed: ""
  used: "1.0"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 1's column on sheet 2.1 is empty. It is the Mach follow-up (scale .4, input -100v, output
    40M), linear: 100 V x .4 x value = 40M requires value = M, and card 33, the same function,
    prints '1.00' at this tap; fraction .4 x M, 1.000 at M 2.50.
- card: 1
  tap: 5
  printed: ""
  used: "1.05"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 1's column on sheet 2.1 is empty. It is the Mach follow-up (scale .4, input -100v, output
    40M), linear: 100 V x .4 x value = 40M requires value = M, and card 33, the same function,
    prints '1.05' at this tap; fraction .4 x M, 1.000 at M 2.50.
- card: 1
  tap: 6
  printed: ""
  used: "1.10"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 1's column on sheet 2.1 is empty. It is the Mach follow-up (scale .4, input -100v, output
    40M), linear: 100 V x .4 x value = 40M requires value = M, and card 33, the same function,
    prints '1.10' at this tap; fraction .4 x M, 1.000 at M 2.50.
- card: 1
  tap: 7
  printed: ""
  used: "1.15"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 1's column on sheet 2.1 is empty. It is the Mach follow-up (scale .4, input -100v, output
    40M), linear: 100 V x .4 x value = 40M requires value = M, and card 33, the same function,
    prints '1.15' at this tap; fraction .4 x M, 1.000 at M 2.50.
- card: 1
  tap: 8
  printed: ""
  used: "1.20"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 1's column on sheet 2.1 is empty. It is the Mach follow-up (scale .4, input -100v, output
    40M), linear: 100 V x .4 x value = 40M requires value = M, and card 33, the same function,
    prints '1.20' at this tap; fraction .4 x M, 1.000 at M 2.50.
- card: 1
  tap: 9
  printed: ""
  used: "1.40"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 1's column on sheet 2.1 is empty. It is the Mach follow-up (scale .4, input -100v, output
    40M), linear: 100 V x .4 x value = 40M requires value = M, and card 33, the same function,
    prints '1.40' at this tap; fraction .4 x M, 1.000 at M 2.50.
- card: 1
  tap: 10
  printed: ""
  used: "1.70"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 1's column on sheet 2.1 is empty. It is the Mach follow-up (scale .4, input -100v, output
    40M), linear: 100 V x .4 x value = 40M requires value = M, and card 33, the same function,
    prints '1.70' at this tap; fraction .4 x M, 1.000 at M 2.50.
- card: 1
  tap: 11
  printed: ""
  used: "2.00"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 1's column on sheet 2.1 is empty. It is the Mach follow-up (scale .4, input -100v, output
    40M), linear: 100 V x .4 x value = 40M requires value = M, and card 33, the same function,
    prints '2.00' at this tap; fraction .4 x M, 1.000 at M 2.50.
- card: 1
  tap: 12
  printed: ""
  used: "2.50"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 1's column on sheet 2.1 is empty. It is the Mach follow-up (scale .4, input -100v, output
    40M), linear: 100 V x .4 x value = 40M requires value = M, and card 33, the same function,
    prints '2.50' at this tap; fraction .4 x M, 1.000 at M 2.50.
- card: 65
  tap: 0
  printed: ""
  used: "0"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 65's column ('Altitude Pot') on sheet 2.9 is empty. It is the altitude follow-up (scale
    1/80,000, input -100v), linear in its shaft: value = h in ft, fraction h/80,000, 1.000 at the
    80,000 ft end tap (rule 1).
- card: 65
  tap: 1
  printed: ""
  used: "5000"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 65's column ('Altitude Pot') on sheet 2.9 is empty. It is the altitude follow-up (scale
    1/80,000, input -100v), linear in its shaft: value = h in ft, fraction h/80,000, 1.000 at the
    80,000 ft end tap (rule 1).
- card: 65
  tap: 2
  printed: ""
  used: "10000"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 65's column ('Altitude Pot') on sheet 2.9 is empty. It is the altitude follow-up (scale
    1/80,000, input -100v), linear in its shaft: value = h in ft, fraction h/80,000, 1.000 at the
    80,000 ft end tap (rule 1).
- card: 65
  tap: 3
  printed: ""
  used: "15000"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 65's column ('Altitude Pot') on sheet 2.9 is empty. It is the altitude follow-up (scale
    1/80,000, input -100v), linear in its shaft: value = h in ft, fraction h/80,000, 1.000 at the
    80,000 ft end tap (rule 1).
- card: 65
  tap: 4
  printed: ""
  used: "20000"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 65's column ('Altitude Pot') on sheet 2.9 is empty. It is the altitude follow-up (scale
    1/80,000, input -100v), linear in its shaft: value = h in ft, fraction h/80,000, 1.000 at the
    80,000 ft end tap (rule 1).
- card: 65
  tap: 5
  printed: ""
  used: "25000"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 65's column ('Altitude Pot') on sheet 2.9 is empty. It is the altitude follow-up (scale
    1/80,000, input -100v), linear in its shaft: value = h in ft, fraction h/80,000, 1.000 at the
    80,000 ft end tap (rule 1).
- card: 65
  tap: 6
  printed: ""
  used: "30000"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 65's column ('Altitude Pot') on sheet 2.9 is empty. It is the altitude follow-up (scale
    1/80,000, input -100v), linear in its shaft: value = h in ft, fraction h/80,000, 1.000 at the
    80,000 ft end tap (rule 1).
- card: 65
  tap: 7
  printed: ""
  used: "35000"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 65's column ('Altitude Pot') on sheet 2.9 is empty. It is the altitude follow-up (scale
    1/80,000, input -100v), linear in its shaft: value = h in ft, fraction h/80,000, 1.000 at the
    80,000 ft end tap (rule 1).
- card: 65
  tap: 8
  printed: ""
  used: "40000"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 65's column ('Altitude Pot') on sheet 2.9 is empty. It is the altitude follow-up (scale
    1/80,000, input -100v), linear in its shaft: value = h in ft, fraction h/80,000, 1.000 at the
    80,000 ft end tap (rule 1).
- card: 65
  tap: 9
  printed: ""
  used: "50000"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 65's column ('Altitude Pot') on sheet 2.9 is empty. It is the altitude follow-up (scale
    1/80,000, input -100v), linear in its shaft: value = h in ft, fraction h/80,000, 1.000 at the
    80,000 ft end tap (rule 1).
- card: 65
  tap: 10
  printed: ""
  used: "60000"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 65's column ('Altitude Pot') on sheet 2.9 is empty. It is the altitude follow-up (scale
    1/80,000, input -100v), linear in its shaft: value = h in ft, fraction h/80,000, 1.000 at the
    80,000 ft end tap (rule 1).
- card: 65
  tap: 11
  printed: ""
  used: "70000"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 65's column ('Altitude Pot') on sheet 2.9 is empty. It is the altitude follow-up (scale
    1/80,000, input -100v), linear in its shaft: value = h in ft, fraction h/80,000, 1.000 at the
    80,000 ft end tap (rule 1).
- card: 65
  tap: 12
  printed: ""
  used: "80000"
  kind: reconstruction
  confidence: certain
  evidence: >-
    Card 65's column ('Altitude Pot') on sheet 2.9 is empty. It is the altitude follow-up (scale
    1/80,000, input -100v), linear in its shaft: value = h in ft, fraction h/80,000, 1.000 at the
    80,000 ft end tap (rule 1).
