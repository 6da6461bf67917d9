# from_file names a CSV that is not there: the error is at the diagram's file parameter.
name: from_file_missing
solver: {method: rk4, t_end: 1.0, dt: 0.1}
blocks:
  - {name: src, type: from_file, params: {file: data/no_such_file.csv}}
  - {name: scope, type: scope}
connections: [src -> scope]
