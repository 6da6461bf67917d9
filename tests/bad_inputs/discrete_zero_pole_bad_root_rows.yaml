# Complex roots are rows [re, im]; a row of three numbers is neither.
name: dzp_rows
blocks:
  - {name: src, type: step}
  - {name: g, type: discrete_zero_pole, sample_time: 0.1, params: {poles: [[0.5, 0.2, 0.1]]}}
  - {name: out, type: terminator}
connections:
  - src -> g
  - g -> out
