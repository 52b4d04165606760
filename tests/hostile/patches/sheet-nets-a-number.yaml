# found by the fuzzer: this problem once had no line
# expect: sheet-nets-a-number.yaml:3: 'nets' must be a mapping
nets: 5
blocks: []
