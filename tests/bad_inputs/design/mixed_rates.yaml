# two sample times in one loop
name: mixed_rates
solver: {method: euler, t_end: 1, dt: 0.01}
blocks:
  - {name: ref, type: constant, params: {value: 1}}
  - {name: err, type: sum, params: {signs: "+-"}}
  - {name: ctrl, type: discrete_transfer_fcn, params: {num: [0.5], den: [1, -0.5]}, sample_time: 0.01}
  - {name: plant, type: discrete_transfer_fcn, params: {num: [1], den: [1, -0.9]}, sample_time: 0.02}
connections:
  - ref -> err.u1
  - plant -> err.u2
  - err -> ctrl
  - ctrl -> plant
