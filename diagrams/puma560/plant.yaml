# Figure 2 of the paper: the PUMA 560 plant. Rigid-body dynamics M(q) q'' + C(q, q') q' + g(q) + F(q') = tau
# (+ tau_dist), integrated from q0, with forward kinematics for the end-effector position.
# Used as a subsystem by the controller diagrams; `joints` is the number of driven joints (the paper's study case
# drives the first three, the wrist locked at zero). `ideal` (default 1 = true, the paper's setting; diagram
# parameters are numbers) ignores the robot file's drive torque limits and encoders; ideal: 0 gives the real arm
# (torques clamped to tau_max, encoder-rounded q_enc).
name: puma560_plant
parameters: {joints: 3, payload: 0.0, ideal: 1}
blocks:
  - {name: tau,      type: inport,  params: {index: 1}}
  - {name: tau_dist, type: inport,  params: {index: 2}}
  - {name: arm,      type: robot_dynamics, params: {model: ../robots/puma560.yaml, joints: $joints, payload: $payload, ideal: $ideal}}
  - {name: fk,       type: robot_fk,       params: {model: ../robots/puma560.yaml, joints: $joints}}
  - {name: q,        type: outport, params: {index: 1}}
  - {name: qd,       type: outport, params: {index: 2}}
  - {name: tool,     type: outport, params: {index: 3}}
  - {name: pose,     type: terminator}
  - {name: rot,      type: terminator}
  - {name: enc,      type: terminator}
  - {name: applied,  type: terminator}
connections:
  - tau -> arm.tau
  - tau_dist -> arm.tau_dist
  - arm.q -> q
  - arm.qd -> qd
  - arm.q -> fk
  - fk.p -> tool
  - fk.rotvec -> rot
  - fk.T -> pose
  - arm.q_enc -> enc
  - arm.tau_applied -> applied
