name: dtf_no_sample_time
blocks:
  - {name: src, type: step}
  - {name: c, type: discrete_transfer_fcn, params: {num: [1], den: [1, -0.5]}}
  - {name: out, type: terminator}
connections:
  - src -> c
  - c -> out
