# expect: inputs_not_mapping.yaml:4: inputs: a mapping of control: signal (de, da, dr, pla), not a list
scenario: x
trim: {mach: 0.9, alt: 30000}
inputs: [de]
