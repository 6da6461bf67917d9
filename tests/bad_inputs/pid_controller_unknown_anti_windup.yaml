name: pidc_anti_windup
blocks:
  - {name: r, type: constant, params: {value: 1.0}}
  - {name: pid, type: pid_controller, params: {p: 1, i: 2, u_max: 5, anti_windup: clamp}}
  - {name: plant, type: transfer_fcn, params: {num: [1], den: [1, 1]}}
connections:
  - r -> pid.setpoint
  - plant -> pid.measurement
  - pid -> plant
