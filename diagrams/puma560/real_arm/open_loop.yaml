# The yardstick: the best open-loop torque profile on the real arm, under the same drive limits and from the same
# start. Each joint gets full torque towards the target for a_i seconds, full torque back for r_i a_i seconds (the
# time-optimal shape of a double integrator has r = 1), then a constant hold torque h_i (gravity at the target,
# which PSO finds). PSO tunes the nine numbers on the nominal arm (open_loop_tune.yaml): no controller could do better on
# this arm without feedback, and a feedback controller that comes close uses its drives about as well as possible.
name: open_loop_real
solver: {method: rk4, t_end: 10.0, dt: 0.001}
parameters: {a1: 0.12, r1: 1.0, h1: 0.0, a2: 0.12, r2: 1.0, h2: 30.0, a3: 0.1, r3: 1.0, h3: 5.0}
blocks:
  - {name: ref,    type: step,      params: {time: 0.0, initial: [0, 0, 0], final: [1, 1, 1]}}
  - {name: tau1,   type: piecewise, params: {times: [0, $a1, "$a1 * (1 + $r1)"], values: [97.6, -97.6, $h1], interpolation: hold}}
  - {name: tau2,   type: piecewise, params: {times: [0, $a2, "$a2 * (1 + $r2)"], values: [186.4, -186.4, $h2], interpolation: hold}}
  - {name: tau3,   type: piecewise, params: {times: [0, $a3, "$a3 * (1 + $r3)"], values: [89.4, -89.4, $h3], interpolation: hold}}
  - {name: tau,    type: mux,       params: {inputs: 3}}
  - {name: zero,   type: constant,  params: {value: [0, 0, 0]}}
  - {name: plant,  type: subsystem, params: {file: plant.yaml, parameters: {joints: 3}}}
  - {name: err,    type: sum,       params: {signs: "+-"}}
  - {name: joints, type: scope, params: {file: joints.csv, labels: [q1, q2, q3, q1_ref, q2_ref, q3_ref]}}
  - {name: torque, type: scope, params: {file: torque.csv, labels: [tau1, tau2, tau3]}}
  - {name: error,  type: scope, params: {file: error.csv, labels: [e1, e2, e3]}}
  - {name: enc,    type: terminator}
connections:
  - tau1 -> tau.u1
  - tau2 -> tau.u2
  - tau3 -> tau.u3
  - tau -> plant.tau
  - zero -> plant.tau_dist
  - plant.q_enc -> enc
  - ref -> err.u1
  - plant.q -> err.u2
  - plant.q -> joints.u1
  - ref -> joints.u2
  - plant.tau_applied -> torque
  - err -> error
