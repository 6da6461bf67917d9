# One delay per element, but two delays for a three-wide signal.
name: delay_width
solver: {method: rk4, t_end: 1.0, dt: 0.01}
blocks:
  - {name: u, type: constant, params: {value: [1, 2, 3]}}
  - {name: d, type: transport_delay, params: {delay: [0.1, 0.2]}}
  - {name: out, type: terminator}
connections:
  - u -> d
  - d -> out
