# element_out_of_range
name: loop
solver: {method: dopri5, t_end: 1}
blocks:
  - {name: ref, type: constant, params: {value: 1}}
  - {name: err, type: sum, params: {signs: "+-"}}
  - {name: ctrl, type: gain, params: {k: 4}}
  - {name: plant, type: transfer_fcn, params: {num: [1], den: [1, 2, 0]}}
  - {name: scope, type: scope, params: {file: y.csv}}
connections:
  - ref -> err.u1
  - plant -> err.u2
  - err -> ctrl
  - ctrl -> plant
  - plant -> scope
