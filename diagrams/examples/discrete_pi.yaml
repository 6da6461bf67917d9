# A discrete PI controller written as one discrete transfer function, C(z) = kp + ki T / (z - 1) =
# (kp z + ki T - kp) / (z - 1) (forward-Euler integral, T = 10 ms), on a continuous first-order plant
# 1/(tau s + 1) integrated by rk4 at 1 ms. With the controller's output held over each period the loop is
# exactly, at the hits t = kT (tests/examples/examples_test.cpp checks it):
#   e[k] = r - y[k],  u[k] = u[k-1] + kp e[k] + (ki T - kp) e[k-1],  y[k+1] = a y[k] + (1 - a) u[k],
# with a = exp(-T/tau) and zero initial values. (sample_time is a number, not an expression: T is written
# out in num too.)
name: discrete_pi
solver: {method: rk4, t_end: 2.0, dt: 1.0e-3, log_dt: 0.01}
parameters: {kp: 2.0, ki: 10.0, tau: 0.2}
blocks:
  - {name: ref,   type: constant,              params: {value: 1.0}}
  - {name: err,   type: sum,                   params: {signs: "+-"}}
  - {name: pi,    type: discrete_transfer_fcn, params: {num: [$kp, "$ki*0.01 - $kp"], den: [1, -1]}, sample_time: 0.01}
  - {name: plant, type: transfer_fcn,          params: {num: [1.0], den: [$tau, 1.0]}}
  - {name: scope, type: scope,                 params: {file: discrete_pi.csv, labels: [r, y, u]}}
connections:
  - ref -> err.u1
  - plant -> err.u2
  - err -> pi
  - pi -> plant
  - ref -> scope.u1
  - plant -> scope.u2
  - pi -> scope.u3
