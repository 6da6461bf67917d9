# The delay input is one number for every element or one per element: here 2 for a 3-wide signal.
name: tau_width
solver: {method: rk4, t_end: 1.0, dt: 0.01}
blocks:
  - {name: u, type: constant, params: {value: [1, 2, 3]}}
  - {name: tau, type: constant, params: {value: [0.1, 0.2]}}
  - {name: d, type: variable_transport_delay, params: {max_delay: 1}}
  - {name: out, type: terminator}
connections:
  - u -> d.u
  - tau -> d.tau
  - d -> out
