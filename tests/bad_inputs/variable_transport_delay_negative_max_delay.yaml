name: negative_max_delay
solver: {method: rk4, t_end: 1.0, dt: 0.01}
blocks:
  - {name: u, type: sine}
  - {name: tau, type: constant, params: {value: 0.1}}
  - {name: d, type: variable_transport_delay, params: {max_delay: -1}}
  - {name: out, type: terminator}
connections:
  - u -> d.u
  - tau -> d.tau
  - d -> out
