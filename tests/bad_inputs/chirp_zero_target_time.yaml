name: chirp_target
blocks:
  - {name: sweep, type: chirp, params: {f0: 0.1, f1: 10, target_time: 0}}
  - {name: out, type: terminator}
connections:
  - sweep -> out
