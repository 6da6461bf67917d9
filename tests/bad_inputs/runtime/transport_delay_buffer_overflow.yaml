# A 1 s delay in a loop under rk4 at dt = 0.1 needs 11 points of history (the stage at t_k + 0.05 reads
# between the points 10 and 9 steps back); 10 run out at the first stage after t = 1.
name: buffer_overflow
solver: {method: rk4, t_end: 3.0, dt: 0.1}
blocks:
  - {name: drive, type: sine, params: {frequency: 3}}
  - {name: sum, type: sum, params: {signs: "+-"}}
  - {name: x, type: integrator, params: {x0: 1}}
  - {name: dead_time, type: transport_delay, params: {delay: 1, buffer_size: 10}}
  - {name: scope, type: scope, params: {file: x.csv, labels: [x]}}
connections:
  - drive -> sum.u1
  - dead_time -> sum.u2
  - sum -> x
  - x -> dead_time
  - x -> scope
