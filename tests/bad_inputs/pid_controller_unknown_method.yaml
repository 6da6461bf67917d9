name: pidc_method
solver: {method: rk4, t_end: 1.0, dt: 0.01}
blocks:
  - {name: r, type: constant, params: {value: 1.0}}
  - {name: pid, type: pid_controller, params: {p: 1, i: 2, integrator_method: tustin}, sample_time: 0.01}
  - {name: plant, type: transfer_fcn, params: {num: [1], den: [1, 1]}}
connections:
  - r -> pid.setpoint
  - plant -> pid.measurement
  - pid -> plant
