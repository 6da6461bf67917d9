# from_file reads an empty CSV: the error is at the CSV's first line.
name: from_file_empty
solver: {method: rk4, t_end: 1.0, dt: 0.1}
blocks:
  - {name: src, type: from_file, params: {file: data/empty.csv}}
  - {name: scope, type: scope}
connections: [src -> scope]
