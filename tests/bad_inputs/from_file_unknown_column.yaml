# from_file asks for a column the CSV's header does not have (a typo).
name: from_file_unknown_column
solver: {method: rk4, t_end: 1.0, dt: 0.1}
blocks:
  - {name: src, type: from_file, params: {file: data/position.csv, columns: [postion]}}
  - {name: scope, type: scope}
connections: [src -> scope]
