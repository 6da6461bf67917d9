# Forward dynamics of a massless arm: M(q) is singular, so q'' is undefined from the first step.
name: singular_mass
solver: {method: rk4, t_end: 1.0, dt: 0.01}
blocks:
  - {name: tau, type: constant, params: {value: [0.1, 0]}}
  - {name: arm, type: robot_dynamics, params: {model: robots/massless.yaml}}
  - {name: scope, type: scope, params: {file: q.csv}}
  - {name: qd, type: terminator}
  - {name: enc, type: terminator}
  - {name: applied, type: terminator}
connections:
  - tau -> arm.tau
  - arm.q -> scope.u1
  - arm.qd -> qd
  - arm.q_enc -> enc
  - arm.tau_applied -> applied
