# Figure 3 of the paper: PID control of the PUMA 560, a 1 rad step on each of the first three joints.
# PSO tunes the nine gains (ctrl.kp[i], ctrl.ki[i], ctrl.kd[i]); see pid_tune.yaml.
# The derivative term reads the measured velocity (derivative: measured): de/dt of eq. 19 for t > 0, without
# the impulse that differentiating the step at t = 0 would give (Simulink's filtered form turns it into a kick Kd N).
name: pid
solver: {method: rk4, t_end: 10.0, dt: 0.001}
blocks:
  - {name: ref,    type: step,      params: {time: 0.0, initial: [0, 0, 0], final: [1, 1, 1]}}
  - {name: ctrl,   type: pid,       params: {kp: [120, 250, 60], ki: [20, 40, 10], kd: [25, 40, 8], derivative: measured}}
  - {name: plant,  type: subsystem, params: {file: plant.yaml, parameters: {joints: 3}}}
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
  - plant.tool -> tool
  - ref -> err.u1
  - plant.q -> err.u2
  - plant.q -> joints.u1
  - ref -> joints.u2
  - ctrl -> torque
  - err -> error
