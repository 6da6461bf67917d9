# B written as one row where a column was meant.
name: dss_b_row
blocks:
  - {name: src, type: step}
  - {name: ss, type: discrete_state_space, sample_time: 0.1, params: {A: [[1, 0.1], [0, 1]], B: [0, 0.1], C: [[1, 0]]}}
  - {name: out, type: terminator}
connections:
  - src -> ss
  - ss -> out
