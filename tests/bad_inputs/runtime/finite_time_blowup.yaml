# x' = x^2, x(0) = 1: x = 1/(1 - t) escapes to infinity at t = 1; the integrator state passes
# solver.max_magnitude (1e100) in the step that crosses t = 1 (rk4 at 0.01 s), before it overflows.
name: blowup
solver: {method: rk4, t_end: 2.0, dt: 0.01}
blocks:
  - {name: sq, type: function, params: {expr: "u0*u0"}}
  - {name: x, type: integrator, params: {x0: 1.0}}
  - {name: scope, type: scope, params: {file: x.csv, labels: [x]}}
connections:
  - x -> sq
  - sq -> x
  - x -> scope.u1
