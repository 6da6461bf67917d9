# a0 = 0 in ascending powers of z^-1: the filter would need future inputs.
name: filter_zero_a0
blocks:
  - {name: src, type: step}
  - {name: f, type: discrete_filter, sample_time: 0.01, params: {num: [1, 0.5], den: [0, 1]}}
  - {name: out, type: terminator}
connections:
  - src -> f
  - f -> out
