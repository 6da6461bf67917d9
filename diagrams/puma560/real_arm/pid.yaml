# The real arm, PID (the paper's eq. 19, derivative on the estimated rate), clamping anti-windup at the drive limits.
# Sampled control as on a real cabinet: the controller runs at 1 kHz (zero-order hold between hits) on the encoder
# angles, with the rate estimated by a filtered difference (no access to the true q'), and its torque reaches the
# drives one sample later (computation delay). The plant saturates at the drives' limits; the torque scope shows
# what they applied. payload, friction_scale and dist are what the controller does not know (real_arm/*_tune.yaml).
name: pid_real
solver: {method: rk4, t_end: 10.0, dt: 0.001}
parameters: {payload: 0.0, friction_scale: 1.0, dist: 0.0}
blocks:
  - {name: ref,    type: step,      params: {time: 0.0, initial: [0, 0, 0], final: [1, 1, 1]}}
  - {name: vel,    type: discrete_derivative, params: {tau: 0.002}, sample_time: 0.001}
  - {name: ctrl,   type: pid,  params: {kp: [400, 800, 300], ki: [50, 100, 50], kd: [40, 60, 20], derivative: measured, tau_max: [97.6, 186.4, 89.4]}, sample_time: 0.001}
  - {name: compute, type: unit_delay, params: {x0: 0}, sample_time: 0.001}
  - {name: plant,  type: subsystem, params: {file: plant.yaml, parameters: {joints: 3, payload: $payload, friction_scale: $friction_scale}}}
  - {name: bump,   type: step,      params: {time: 5.0, initial: [0, 0, 0], final: [1, 1, 1]}}
  - {name: dist,   type: gain,      params: {k: $dist}}
  - {name: err,    type: sum,       params: {signs: "+-"}}
  - {name: joints, type: scope, params: {file: joints.csv, labels: [q1, q2, q3, q1_ref, q2_ref, q3_ref]}}
  - {name: torque, type: scope, params: {file: torque.csv, labels: [tau1, tau2, tau3]}}
  - {name: error,  type: scope, params: {file: error.csv, labels: [e1, e2, e3]}}
connections:
  - ref -> ctrl.ref
  - plant.q_enc -> ctrl.q
  - plant.q_enc -> vel
  - vel -> ctrl.qd
  - ctrl -> compute
  - compute -> plant.tau
  - bump -> dist
  - dist -> plant.tau_dist
  - ref -> err.u1
  - plant.q -> err.u2
  - plant.q -> joints.u1
  - ref -> joints.u2
  - plant.tau_applied -> torque
  - err -> error
