# from_file names a time column the CSV's header does not have.
name: from_file_unknown_time_column
solver: {method: rk4, t_end: 1.0, dt: 0.1}
blocks:
  - {name: src, type: from_file, params: {file: data/position.csv, time_column: time}}
  - {name: scope, type: scope}
connections: [src -> scope]
