# stage: flight
# expect: rudder_sine_beyond_travel.yaml:7: inputs: dr: the rudder would reach
# expect: its travel is -50 to +50 deg
scenario: x
trim: {mach: 0.9, alt: 30000}
inputs:
  dr: {sine: {amplitude: 60, freq_hz: 0.5}}
