name: sg_waveform
blocks:
  - {name: gen, type: signal_generator, params: {waveform: triangle, frequency: 2}}
  - {name: out, type: terminator}
connections:
  - gen -> out
