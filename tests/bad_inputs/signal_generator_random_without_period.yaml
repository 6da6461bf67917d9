# A random wave needs the time each value is held.
name: sg_random
blocks:
  - {name: gen, type: signal_generator, params: {waveform: random, amplitude: 0.5}}
  - {name: out, type: terminator}
connections:
  - gen -> out
