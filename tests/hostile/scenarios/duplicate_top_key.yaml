# expect: duplicate_top_key.yaml:4: YAML: duplicate key 'trim'
scenario: twice
trim: {mach: 0.9, alt: 30000}
trim: {mach: 1.2, alt: 40000}
