# from_file reads a CSV with a row of fewer cells than the header.
name: from_file_ragged_row
solver: {method: rk4, t_end: 1.0, dt: 0.1}
blocks:
  - {name: src, type: from_file, params: {file: data/ragged.csv}}
  - {name: scope, type: scope}
connections: [src -> scope]
