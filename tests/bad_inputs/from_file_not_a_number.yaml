# from_file reads a CSV with a cell that is not a number.
name: from_file_not_a_number
solver: {method: rk4, t_end: 1.0, dt: 0.1}
blocks:
  - {name: src, type: from_file, params: {file: data/not_a_number.csv}}
  - {name: scope, type: scope}
connections: [src -> scope]
