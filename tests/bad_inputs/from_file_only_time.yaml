# from_file reads a CSV that has a time column and nothing else.
name: from_file_only_time
solver: {method: rk4, t_end: 1.0, dt: 0.1}
blocks:
  - {name: src, type: from_file, params: {file: data/only_time.csv}}
  - {name: scope, type: scope}
connections: [src -> scope]
