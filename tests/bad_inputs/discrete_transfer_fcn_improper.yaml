# A discrete transfer function with more zeros than poles would need future inputs.
name: dtf_improper
blocks:
  - {name: src, type: step}
  - {name: c, type: discrete_transfer_fcn, sample_time: 0.01, params: {num: [1, 0, 0], den: [1, -1]}}
  - {name: out, type: terminator}
connections:
  - src -> c
  - c -> out
