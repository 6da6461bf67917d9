# ismc_6dof.yaml with the controller sampled at 1 kHz, as a real arm's: the controller (M, C q' + g of its
# model) runs once per 1 ms step and holds its torque, the plant's forward dynamics at every rk4 stage. The
# benchmark of the engine (bench/engine_overhead_bench.cpp) runs both.
# Six-joint variant: a 1 rad step on every joint of the PUMA 560 (all six driven).
# tau = M(q)(q_d'' - 2 mu e' - mu^2 e) + C q' + g - K sat(s/phi). PSO tunes (K, mu). See ismc_tune.yaml.
# The controller's model is the arm's own (rigid bodies, motor inertia, friction), as in the paper's study;
# the *_robust diagrams add what it does not know (a payload, a torque disturbance). start_on_surface: the
# integral starts where s(0) = 0 (Utkin's integral sliding mode: no reaching phase).
name: ismc_6dof_sampled
solver: {method: rk4, t_end: 10.0, dt: 0.001}
parameters: {K: 50.0, mu: 5.0, phi: 0.05}
blocks:
  - {name: ref,    type: step,      params: {time: 0.0, initial: [0, 0, 0, 0, 0, 0], final: [1, 1, 1, 1, 1, 1]}}
  - {name: ctrl,   type: ismc,      params: {model: ../robots/puma560.yaml, joints: 6, lambda: $mu, k: $K, phi: $phi, start_on_surface: true}, sample_time: 0.001}
  - {name: plant,  type: subsystem, params: {file: plant.yaml, parameters: {joints: 6}}}
  - {name: err,    type: sum,       params: {signs: "+-"}}
  - {name: joints, type: scope, params: {file: joints.csv, labels: [q1, q2, q3, q4, q5, q6, q1_ref, q2_ref, q3_ref, q4_ref, q5_ref, q6_ref]}}
  - {name: torque, type: scope, params: {file: torque.csv, labels: [tau1, tau2, tau3, tau4, tau5, tau6]}}
  - {name: error,  type: scope, params: {file: error.csv, labels: [e1, e2, e3, e4, e5, e6]}}
  - {name: tool,   type: terminator}
connections:
  - ref -> ctrl.ref
  - plant.q -> ctrl.q
  - plant.qd -> ctrl.qd
  - ctrl -> plant.tau
  - plant.tool -> tool
  - ref -> err.u1
  - plant.q -> err.u2
  - plant.q -> joints.u1
  - ref -> joints.u2
  - ctrl -> torque
  - err -> error
