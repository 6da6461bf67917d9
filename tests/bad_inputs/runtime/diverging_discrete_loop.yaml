# A discrete loop with gain 1.1 around a unit delay: y(k+1) = 1.1 y(k), finite for thousands of steps, past
# solver.max_magnitude (1e100) at step 2416 (1.1^2416 = 1.05e100), long before it would overflow.
name: diverging_discrete_loop
solver: {method: rk4, t_end: 10.0, dt: 0.001}
blocks:
  - {name: z, type: unit_delay, sample_time: 0.001, params: {x0: 1.0}}
  - {name: g, type: gain, params: {k: 1.1}}
  - {name: scope, type: scope, params: {file: y.csv, labels: [y]}}
connections:
  - z -> g
  - g -> z
  - z -> scope
