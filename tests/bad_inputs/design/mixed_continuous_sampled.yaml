# a sampled controller on a continuous plant
name: hybrid
solver: {method: rk4, t_end: 1, dt: 0.001}
blocks:
  - {name: ref, type: constant, params: {value: 1}}
  - {name: err, type: sum, params: {signs: "+-"}}
  - {name: ctrl, type: discrete_transfer_fcn, params: {num: [0.5], den: [1, -0.5]}, sample_time: 0.01}
  - {name: plant, type: transfer_fcn, params: {num: [1], den: [0.2, 1]}}
connections:
  - ref -> err.u1
  - plant -> err.u2
  - err -> ctrl
  - ctrl -> plant
