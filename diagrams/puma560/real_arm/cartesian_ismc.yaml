# The real arm in task space, ISMC (eq. 40) with a boundary layer phi: the Cartesian variant of the paper's Figure 3.
# A step of the tool point at t = 0, from where the tool is at q = 0 to where it is at q = (0.3, -0.3, -0.3)
# (wrist locked at zero; both points from `blocksim robot puma560 fkine`), is turned into joint references by
# inverse kinematics (damped least squares from q0 = 0); the sampled controller, its rate estimate, its
# computation delay and the plant are exactly those of real_arm/ismc.yaml (same block names: a tuned best.yaml
# of real_arm/ismc_tune.yaml applies with --params). Forward kinematics of the TRUE joint angles gives the tool
# point that tool.csv records beside its target.
# One default differs from real_arm/ismc.yaml: K = 50 (not 10) on every joint. With K = 10 joint 1 creeps
# against the drive's Coulomb friction (which the controller does not compensate): the tool is 10 mm off at
# t = 1 s and still 1.3 mm off at 8 s; with K = 50 it is within 0.3 mm from t = 1 s on
# (tests/examples/cartesian_test.cpp). A tuned best.yaml sets K anyway.
name: cartesian_ismc_real
solver: {method: rk4, t_end: 10.0, dt: 0.001}
parameters: {payload: 0.0, friction_scale: 1.0, dist: 0.0}
blocks:
  - {name: target, type: step,     params: {time: 0.0, initial: [0.4521, -0.15005, 0.4318], final: [0.6873618652178625, 0.05556086370037916, 0.21731205107171342]}}
  - {name: ik,     type: robot_ik, params: {model: puma560, joints: 3, q0: 0}}
  - {name: vel,    type: discrete_derivative, params: {tau: 0.002}, sample_time: 0.001}
  - {name: ctrl,   type: ismc, params: {model: puma560, joints: 3, lambda: [15, 15, 15], k: [50, 50, 50], phi: 0.05, tau_max: [97.6, 186.4, 89.4], friction_comp: 0, start_on_surface: true}, sample_time: 0.001}
  - {name: compute, type: unit_delay, params: {x0: 0}, sample_time: 0.001}
  - {name: plant,  type: subsystem, params: {file: plant.yaml, parameters: {joints: 3, payload: $payload, friction_scale: $friction_scale}}}
  - {name: bump,   type: step,     params: {time: 5.0, initial: [0, 0, 0], final: [1, 1, 1]}}
  - {name: dist,   type: gain,     params: {k: $dist}}
  - {name: fk,     type: robot_fk, params: {model: puma560, joints: 3}}
  - {name: fk_rot, type: terminator}
  - {name: fk_T,   type: terminator}
  - {name: tool,   type: scope, params: {file: tool.csv, labels: [x, y, z, x_ref, y_ref, z_ref]}}
  - {name: joints, type: scope, params: {file: joints.csv, labels: [q1, q2, q3, q1_ref, q2_ref, q3_ref]}}
  - {name: torque, type: scope, params: {file: torque.csv, labels: [tau1, tau2, tau3]}}
connections:
  - target -> ik
  - ik -> ctrl.ref
  - plant.q_enc -> ctrl.q
  - plant.q_enc -> vel
  - vel -> ctrl.qd
  - ctrl -> compute
  - compute -> plant.tau
  - bump -> dist
  - dist -> plant.tau_dist
  - plant.q -> fk
  - fk.p -> tool.u1
  - fk.rotvec -> fk_rot
  - fk.T -> fk_T
  - target -> tool.u2
  - plant.q -> joints.u1
  - ik -> joints.u2
  - plant.tau_applied -> torque
