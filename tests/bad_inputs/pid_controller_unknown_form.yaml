name: pidc_form
blocks:
  - {name: r, type: constant, params: {value: 1.0}}
  - {name: pid, type: pid_controller, params: {form: paralel, p: 1}}
  - {name: plant, type: transfer_fcn, params: {num: [1], den: [1, 1]}}
connections:
  - r -> pid.setpoint
  - plant -> pid.measurement
  - pid -> plant
