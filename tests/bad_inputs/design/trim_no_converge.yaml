# a pendulum held at 2 rad with no torque to hold it there: no operating point exists
name: pendulum
solver: {method: dopri5, t_end: 1}
blocks:
  - {name: torque, type: constant, params: {value: 0}}
  - {name: accel, type: function, params: {expr: "-9.81 / 0.7 * sin(u0) + u1"}}
  - {name: in, type: mux, params: {inputs: 2}}
  - {name: omega, type: integrator, params: {x0: 0}}
  - {name: theta, type: integrator, params: {x0: 0}}
connections:
  - theta -> in.u1
  - torque -> in.u2
  - in -> accel
  - accel -> omega
  - omega -> theta
