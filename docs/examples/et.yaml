# A bouncing ball whose event tolerance is out of range: event_tol must be in (0, 1e-3].
name: et
solver: {method: dopri5, t_end: 2.0, rtol: 1.0e-8, atol: 1.0e-10, event_tol: 1}
blocks:
  - {name: g, type: constant, params: {value: -9.81}}
  - {name: vel, type: integrator, params: {x0: 0, reset: falling, x0_source: external, state_port: true}}
  - {name: pos, type: integrator, params: {x0: 1}}
  - {name: bounce, type: gain, params: {k: -0.8}}
connections:
  - g -> vel.u
  - vel.y -> pos.u
  - pos.y -> vel.reset
  - vel.state -> bounce
  - bounce -> vel.x0
