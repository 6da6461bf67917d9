# from_file reads a CSV with a gap written as an empty cell.
name: from_file_gap_empty
solver: {method: rk4, t_end: 1.0, dt: 0.1}
blocks:
  - {name: src, type: from_file, params: {file: data/gap_empty.csv}}
  - {name: scope, type: scope}
connections: [src -> scope]
