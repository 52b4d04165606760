# expect: duplicate_trim_key.yaml:3: YAML: duplicate key 'mach'
scenario: twice
trim: {mach: 0.9, mach: 1.2, alt: 30000}
