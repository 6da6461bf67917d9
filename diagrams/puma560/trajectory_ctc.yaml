# A smooth move of all six PUMA 560 joints, tracked by computed-torque control: a jtraj quintic from the
# zero pose to q_goal in 2 s (from t = 0.5 s), its position, velocity and acceleration fed to the
# controller's ref, ref_d and ref_dd. The controller's model is the arm's own, so with the feed-forward the
# tracking error obeys e'' + kd e' + kp e = 0 from e(0) = 0, e'(0) = 0: it stays zero up to the solver's
# error, and the torque is the inverse dynamics of the trajectory.
name: trajectory_ctc
solver: {method: rk4, t_end: 3.0, dt: 0.001}
parameters: {kp: 400.0, kd: 40.0}
blocks:
  - {name: traj,   type: jtraj, params: {q0: 0, qf: [0.8, -0.6, 0.5, 1.0, -0.7, 1.2], duration: 2, t_start: 0.5}}
  - {name: ctrl,   type: computed_torque, params: {model: ../robots/puma560.yaml, joints: 6, kp: $kp, kd: $kd}}
  - {name: plant,  type: subsystem, params: {file: plant.yaml, parameters: {joints: 6}}}
  - {name: err,    type: sum, params: {signs: "+-"}}
  - {name: joints, type: scope, params: {file: joints.csv, labels: [q1, q2, q3, q4, q5, q6, q1_ref, q2_ref, q3_ref, q4_ref, q5_ref, q6_ref]}}
  - {name: torque, type: scope, params: {file: torque.csv, labels: [tau1, tau2, tau3, tau4, tau5, tau6]}}
  - {name: error,  type: scope, params: {file: error.csv, labels: [e1, e2, e3, e4, e5, e6]}}
  - {name: tool,   type: terminator}
connections:
  - traj.q -> ctrl.ref
  - traj.qd -> ctrl.ref_d
  - traj.qdd -> ctrl.ref_dd
  - plant.q -> ctrl.q
  - plant.qd -> ctrl.qd
  - ctrl -> plant.tau
  - plant.tool -> tool
  - traj.q -> err.u1
  - plant.q -> err.u2
  - plant.q -> joints.u1
  - traj.q -> joints.u2
  - ctrl -> torque
  - err -> error
