# A unit mass under PD control of a unit step: the loop of the README's study example.
# Scopes: resp.csv (x1, the position; x1_ref, the step) and force.csv (f1, the control force).
name: pd_mass
description: PD control of a mass m, x'' = (kp (r - x) - kd x') / m
solver: {method: rk4, t_end: 4.0, dt: 0.005, log_dt: 0.01}
parameters: {kp: 4.0, kd: 1.0, m: 1.0}
blocks:
  - {name: ref, type: step, params: {time: 0.0, initial: 0.0, final: 1.0}}
  - {name: err, type: sum, params: {signs: "+-"}}
  - {name: p, type: gain, params: {k: $kp}}
  - {name: d, type: gain, params: {k: $kd}}
  - {name: u, type: sum, params: {signs: "+-"}}
  - {name: acc, type: gain, params: {k: "1/$m"}}
  - {name: vel, type: integrator, params: {x0: 0.0}}
  - {name: pos, type: integrator, params: {x0: 0.0}}
  - {name: resp, type: scope, params: {file: resp.csv, labels: [x1, x1_ref]}}
  - {name: force, type: scope, params: {file: force.csv, labels: [f1]}}
connections:
  - ref -> err.u1
  - pos -> err.u2
  - err -> p
  - p -> u.u1
  - vel -> d
  - d -> u.u2
  - u -> acc
  - acc -> vel
  - vel -> pos
  - pos -> resp.u1
  - ref -> resp.u2
  - u -> force
