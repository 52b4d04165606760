# expect: duplicate_state.yaml:4: YAML: duplicate key 'phi'
scenario: twice
trim: {mach: 0.9, alt: 30000}
ics: {phi: 10, phi: 20}
