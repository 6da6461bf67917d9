# from_file with an interpolation it does not know.
name: from_file_unknown_interpolation
solver: {method: rk4, t_end: 1.0, dt: 0.1}
blocks:
  - {name: src, type: from_file, params: {file: data/short.csv, interpolation: cubic}}
  - {name: scope, type: scope}
connections: [src -> scope]
