name: scope_mat_version
blocks:
  - {name: c, type: constant, params: {value: 1}}
  - {name: log, type: scope, params: {format: mat, mat_version: 6}}
connections:
  - c -> log
