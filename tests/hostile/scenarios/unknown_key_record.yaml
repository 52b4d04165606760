# expect: unknown_key_record.yaml:5: unknown key 'recrod'
# expect: did you mean 'record'?
scenario: typo
trim: {mach: 0.9, alt: 30000}
recrod: [2a]
