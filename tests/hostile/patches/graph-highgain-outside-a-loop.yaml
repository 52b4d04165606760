# expect: high-gain amplifier is not inside a feedback loop
blocks:
  - {name: H1, kind: highgain, in: {+ref: 1}, out: h}
