# from_file with extrapolation: error runs past the last row of its CSV (t=0.5): the run stops there.
name: from_file_past_end
solver: {method: rk4, t_end: 1.0, dt: 0.125}
blocks:
  - {name: src, type: from_file, params: {file: ../data/short.csv, extrapolation: error}}
  - {name: scope, type: scope, params: {file: past_end.csv}}
connections: [src -> scope]
