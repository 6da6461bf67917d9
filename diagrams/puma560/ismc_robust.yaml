# Robustness variant: the plant carries a payload the controller does not know ($payload, default 2 kg) and
# a torque disturbance (band-limited noise plus a 5 N m step at t = 5 s) enters at tau_dist.
name: ismc_robust
solver: {method: rk4, t_end: 10.0, dt: 0.001}
parameters: {payload: 2.0, K: 50.0, mu: 5.0, phi: 0.05}
blocks:
  - {name: ref,    type: step,      params: {time: 0.0, initial: [0, 0, 0], final: [1, 1, 1]}}
  - {name: ctrl,   type: ismc,      params: {model: ../robots/puma560.yaml, joints: 3, lambda: $mu, k: $K, phi: $phi, start_on_surface: true}}
  - {name: plant,  type: subsystem, params: {file: plant.yaml, parameters: {joints: 3, payload: $payload}}}
  - {name: noise,  type: noise,     params: {variance: 0.5, seed: 7}, sample_time: 0.01}
  - {name: bump,   type: step,      params: {time: 5.0, initial: [0, 0, 0], final: [5, 5, 5]}}
  - {name: dist,   type: sum,       params: {signs: "++"}}
  - {name: err,    type: sum,       params: {signs: "+-"}}
  - {name: joints, type: scope, params: {file: joints.csv, labels: [q1, q2, q3, q1_ref, q2_ref, q3_ref]}}
  - {name: torque, type: scope, params: {file: torque.csv, labels: [tau1, tau2, tau3]}}
  - {name: error,  type: scope, params: {file: error.csv, labels: [e1, e2, e3]}}
  - {name: tool,   type: terminator}
connections:
  - ref -> ctrl.ref
  - plant.q -> ctrl.q
  - plant.qd -> ctrl.qd
  - ctrl -> plant.tau
  - noise -> dist.u1
  - bump -> dist.u2
  - dist -> plant.tau_dist
  - plant.tool -> tool
  - ref -> err.u1
  - plant.q -> err.u2
  - plant.q -> joints.u1
  - ref -> joints.u2
  - ctrl -> torque
  - err -> error
