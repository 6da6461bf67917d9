# The output limits swapped: u_min above u_max.
name: pidc_limits
blocks:
  - {name: r, type: constant, params: {value: 1.0}}
  - {name: pid, type: pid_controller, params: {p: 1, u_min: 5, u_max: -5}}
  - {name: plant, type: transfer_fcn, params: {num: [1], den: [1, 1]}}
connections:
  - r -> pid.setpoint
  - plant -> pid.measurement
  - pid -> plant
