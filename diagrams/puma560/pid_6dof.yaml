# Six-joint variant: a 1 rad step on every joint of the PUMA 560 (all six driven).
# PSO tunes the nine gains (ctrl.kp[i], ctrl.ki[i], ctrl.kd[i]); see pid_tune.yaml.
# The derivative term reads the measured velocity (derivative: measured): de/dt of eq. 19 for t > 0, without
# the impulse that differentiating the step at t = 0 would give (Simulink's filtered form turns it into a kick Kd N).
name: pid_6dof
solver: {method: rk4, t_end: 10.0, dt: 0.001}
blocks:
  - {name: ref,    type: step,      params: {time: 0.0, initial: [0, 0, 0, 0, 0, 0], final: [1, 1, 1, 1, 1, 1]}}
  - {name: ctrl,   type: pid,       params: {kp: [120, 250, 60, 10, 10, 10], ki: [20, 40, 10, 1, 1, 1], kd: [25, 40, 8, 1, 1, 1], derivative: measured}}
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
