# from_file reads a CSV with a header and no rows.
name: from_file_header_only
solver: {method: rk4, t_end: 1.0, dt: 0.1}
blocks:
  - {name: src, type: from_file, params: {file: data/header_only.csv}}
  - {name: scope, type: scope}
connections: [src -> scope]
