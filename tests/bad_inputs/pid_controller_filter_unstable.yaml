# A discrete PID whose forward Euler derivative filter is unstable: N T = 100 * 0.05 = 5 >= 2.
name: pidc_unstable
solver: {method: rk4, t_end: 1.0, dt: 0.01}
blocks:
  - {name: r, type: constant, params: {value: 1.0}}
  - {name: pid, type: pid_controller, params: {p: 1, i: 1, d: 0.1, n: 100}, sample_time: 0.05}
  - {name: plant, type: transfer_fcn, params: {num: [1], den: [1, 1]}}
connections:
  - r -> pid.setpoint
  - plant -> pid.measurement
  - pid -> plant
