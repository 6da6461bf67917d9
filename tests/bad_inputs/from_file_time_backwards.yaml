# from_file reads a CSV whose time goes back.
name: from_file_time_backwards
solver: {method: rk4, t_end: 1.0, dt: 0.1}
blocks:
  - {name: src, type: from_file, params: {file: data/backwards.csv}}
  - {name: scope, type: scope}
connections: [src -> scope]
