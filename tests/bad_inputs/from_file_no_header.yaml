# from_file reads a CSV whose first line is numbers, not column names.
name: from_file_no_header
solver: {method: rk4, t_end: 1.0, dt: 0.1}
blocks:
  - {name: src, type: from_file, params: {file: data/no_header.csv}}
  - {name: scope, type: scope}
connections: [src -> scope]
