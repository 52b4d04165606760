# stage: flight
# error: PatchError
# expect: no such patch file or folder
scenario: x
patch: ./no-such-patch
trim: {mach: 0.9, alt: 30000}
