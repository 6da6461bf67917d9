# den's first coefficient (of the highest power of z) is 0: a typo for [1, -0.5] or a missing term.
name: dtf_zero_leading
blocks:
  - {name: src, type: step}
  - {name: c, type: discrete_transfer_fcn, sample_time: 0.01, params: {num: [1], den: [0, 1, -0.5]}}
  - {name: out, type: terminator}
connections:
  - src -> c
  - c -> out
