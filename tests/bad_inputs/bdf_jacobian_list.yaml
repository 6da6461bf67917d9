# solver.jacobian is one word, not a list.
name: bdf_jacobian_list
solver:
  method: bdf
  t_end: 1.0
  jacobian: [auto, dq]
blocks:
  - {name: src, type: constant, params: {value: 1.0}}
  - {name: x, type: integrator, params: {x0: 0}}
  - {name: scope, type: scope, params: {file: x.csv, labels: [x]}}
connections:
  - src -> x
  - x -> scope
