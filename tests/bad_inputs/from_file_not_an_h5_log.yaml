# from_file reads a .h5 file that is not an HDF5 file (a CSV renamed).
name: from_file_not_an_h5_log
solver: {method: rk4, t_end: 1.0, dt: 0.1}
blocks:
  - {name: src, type: from_file, params: {file: data/not_hdf5.h5}}
  - {name: scope, type: scope}
connections: [src -> scope]
