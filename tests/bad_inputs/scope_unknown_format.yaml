name: scope_unknown_format
blocks:
  - {name: c, type: constant, params: {value: 1}}
  - {name: log, type: scope, params: {format: hdf}}
connections:
  - c -> log
