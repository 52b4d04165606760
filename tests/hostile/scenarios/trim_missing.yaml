# expect: trim: missing: give the start, {mach: M, alt: FT}
scenario: nowhere
t_end: 5
