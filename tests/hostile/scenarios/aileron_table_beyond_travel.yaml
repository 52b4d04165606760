# stage: flight
# expect: aileron_table_beyond_travel.yaml:6: inputs: da: the aileron would reach -55 deg
scenario: x
trim: {mach: 0.9, alt: 30000}
inputs:
  da: {table: [[0, 0], [1, -55], [2, 0]]}
