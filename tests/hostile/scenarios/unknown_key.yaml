# expect: unknown_key.yaml:5: unknown key 'tend'
# expect: did you mean 't_end'?
scenario: typo
trim: {mach: 0.9, alt: 30000}
tend: 10
