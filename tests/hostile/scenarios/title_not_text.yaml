# expect: title_not_text.yaml:2: scenario: a title, in text, not a list
scenario: [1, 2]
trim: {mach: 0.9, alt: 30000}
