# expect: patch_not_a_path.yaml:3: patch: a patch file or folder, as a path, not 5
scenario: p
patch: 5
trim: {mach: 0.9, alt: 30000}
