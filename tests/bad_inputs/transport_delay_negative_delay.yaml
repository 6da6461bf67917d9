# A delay is how long ago the output's input was: it cannot be negative (that would read the future).
name: negative_delay
solver: {method: rk4, t_end: 1.0, dt: 0.01}
blocks:
  - {name: u, type: sine}
  - {name: d, type: transport_delay, params: {delay: -0.1}}
  - {name: out, type: terminator}
connections:
  - u -> d
  - d -> out
