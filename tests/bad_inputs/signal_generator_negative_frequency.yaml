name: sg_frequency
blocks:
  - {name: gen, type: signal_generator, params: {waveform: square, frequency: -2}}
  - {name: out, type: terminator}
connections:
  - gen -> out
