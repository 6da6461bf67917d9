# The real arm following a smooth reference, ISMC: the tracking experiment of real_arm_study.yaml. The
# sampled controller, its rate estimate, its computation delay and the plant are exactly those of
# real_arm/ismc.yaml (same block names: a tuned best.yaml of real_arm/ismc_tune.yaml applies with --params), but
# the reference is a jtraj quintic, the paper's 1 rad on each of the first three joints in 2 s from t = 0.5 s
# with zero velocity and acceleration at both ends, whose velocity (and acceleration) feed the controller's
# ref_d and ref_dd. No disturbance. The drives' limits still hold: the torque scope shows what they applied.
name: tracking_ismc_real
solver: {method: rk4, t_end: 4.0, dt: 0.001}
parameters: {payload: 0.0, friction_scale: 1.0}
blocks:
  - {name: ref,    type: jtraj, params: {q0: 0, qf: [1, 1, 1], duration: 2, t_start: 0.5}}
  - {name: vel,    type: discrete_derivative, params: {tau: 0.002}, sample_time: 0.001}
  - {name: ctrl,   type: ismc, params: {model: puma560, joints: 3, lambda: [15, 15, 15], k: [10, 10, 10], phi: 0.05, tau_max: [97.6, 186.4, 89.4], friction_comp: 0, start_on_surface: true}, sample_time: 0.001}
  - {name: compute, type: unit_delay, params: {x0: 0}, sample_time: 0.001}
  - {name: plant,  type: subsystem, params: {file: plant.yaml, parameters: {joints: 3, payload: $payload, friction_scale: $friction_scale}}}
  - {name: no_dist, type: constant, params: {value: [0, 0, 0]}}
  - {name: err,    type: sum,       params: {signs: "+-"}}
  - {name: joints, type: scope, params: {file: joints.csv, labels: [q1, q2, q3, q1_ref, q2_ref, q3_ref]}}
  - {name: torque, type: scope, params: {file: torque.csv, labels: [tau1, tau2, tau3]}}
  - {name: error,  type: scope, params: {file: error.csv, labels: [e1, e2, e3]}}
connections:
  - ref.q -> ctrl.ref
  - ref.qd -> ctrl.ref_d
  - ref.qdd -> ctrl.ref_dd
  - plant.q_enc -> ctrl.q
  - plant.q_enc -> vel
  - vel -> ctrl.qd
  - ctrl -> compute
  - compute -> plant.tau
  - no_dist -> plant.tau_dist
  - ref.q -> err.u1
  - plant.q -> err.u2
  - plant.q -> joints.u1
  - ref.q -> joints.u2
  - plant.tau_applied -> torque
  - err -> error
