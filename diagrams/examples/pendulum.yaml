# A damped pendulum driven by a torque (per unit inertia): theta'' = -g/l sin(theta) - c theta' + torque.
#   blocksim step diagrams/examples/pendulum.yaml --in torque.y --out theta.y --amplitude 10 --t-end 4 -o step.png
name: pendulum
solver: {method: dopri5, t_end: 5}
parameters: {g: 9.81, l: 0.7, c: 1.5}
blocks:
  - {name: torque, type: constant, params: {value: 0}}
  - {name: accel, type: function, params: {expr: "-$g / $l * sin(u0) - $c * u2 + u1"}}
  - {name: in, type: mux, params: {inputs: 3}}
  - {name: omega, type: integrator, params: {x0: 0}}
  - {name: theta, type: integrator, params: {x0: 0}}
connections:
  - theta -> in.u1
  - torque -> in.u2
  - omega -> in.u3
  - in -> accel
  - accel -> omega
  - omega -> theta
