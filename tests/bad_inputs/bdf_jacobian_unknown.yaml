# The Jacobian is auto (the blocks' partials where they all give them) or dq (difference quotients).
name: bdf_jacobian_unknown
solver: {method: bdf, t_end: 1.0, jacobian: atuo}
blocks:
  - {name: src, type: constant, params: {value: 1.0}}
  - {name: x, type: integrator, params: {x0: 0}}
  - {name: scope, type: scope, params: {file: x.csv, labels: [x]}}
connections:
  - src -> x
  - x -> scope
