# from_file names a time column in an HDF5 scope log, whose time is always its column t.
name: from_file_binary_time_column
solver: {method: rk4, t_end: 1.0, dt: 0.1}
blocks:
  - {name: src, type: from_file, params: {file: data/not_hdf5.h5, time_column: time}}
  - {name: scope, type: scope}
connections: [src -> scope]
