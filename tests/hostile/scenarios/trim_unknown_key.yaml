# expect: trim_unknown_key.yaml:4: trim: unknown key 'altitude' (keys: mach, alt); did you mean 'alt'?
# expect: trim: needs alt
scenario: x
trim: {mach: 0.9, altitude: 30000}
