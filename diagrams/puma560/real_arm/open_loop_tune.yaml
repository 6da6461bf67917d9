# The open-loop yardstick of the real-arm study: switch times a_i, r_i a_i and hold torques h_i of open_loop.yaml on
# the nominal arm, the whole 10 s horizon (a hold torque that is slightly off drifts, and the drift counts).
# A large swarm and budget: every controller's MSE is given as a ratio to this one, so it must be a strong one.
diagram: open_loop.yaml
tunables:
  - {name: a1, lower: 0.02, upper: 0.5, scale: log}
  - {name: r1, lower: 0.02, upper: 2.0}
  - {name: h1, lower: -20, upper: 20}
  - {name: a2, lower: 0.02, upper: 0.5, scale: log}
  - {name: r2, lower: 0.02, upper: 2.0}
  - {name: h2, lower: -100, upper: 100}
  - {name: a3, lower: 0.02, upper: 0.5, scale: log}
  - {name: r3, lower: 0.02, upper: 2.0}
  - {name: h3, lower: -50, upper: 50}
objective:
  terms:
    - {metric: mse, scope: joints, columns: [q1, q2, q3], ref: [q1_ref, q2_ref, q3_ref], weight: 1}
pso: {variant: constriction, particles: 40, iterations: 150, seed: 1}
