# x' = x^2, x(0) = 1 on bdf: the solution 1/(1 - t) blows up at t = 1.
name: blow
solver: {method: bdf, t_end: 2.0, log_dt: 0.1}
blocks:
  - {name: x, type: integrator, params: {x0: 1}}
  - {name: sq, type: function, params: {expr: "u0^2"}}
  - {name: scope, type: scope, params: {file: x.csv, labels: [x]}}
connections: [x -> sq, sq -> x, x -> scope]
