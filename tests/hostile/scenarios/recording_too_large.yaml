# expect: recording_too_large.yaml:6: t_end: the recording would take
# expect: more than the 1 GiB a run may record
# expect: record less, every n-th step with n ≥ 52,155 (every), fewer nets (record) or a shorter run (t_end)
scenario: x
trim: {mach: 0.9, alt: 30000}
t_end: 1e9
