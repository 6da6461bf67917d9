# Beyond the paper: PSO tuning of the ISMC (K, mu) for robustness. The objective is the mean square joint error
# averaged over three payloads the controller does not know (0, 2.5 and 5 kg) with the torque disturbance of
# ismc_robust.yaml. On the nominal arm (ismc_tune.yaml) the switching gain K never matters, because the
# controller never leaves its surface; here it does, and PSO can see it.
#   blocksim tune diagrams/puma560/ismc_robust_tune.yaml
#   blocksim sweep diagrams/puma560/ismc_robust_sweep.yaml --params out/tune/ismc_robust_tune/best.yaml
diagram: ismc_robust.yaml
tunables:
  - {name: K,  lower: 0.1, upper: 200}
  - {name: mu, lower: 0.1, upper: 100, scale: log}
objective:
  terms:
    - {metric: mse, scope: joints, columns: [q1, q2, q3], ref: [q1_ref, q2_ref, q3_ref], weight: 1}
    - {metric: final_error, scope: joints, columns: [q1, q2, q3], ref: [q1_ref, q2_ref, q3_ref], weight: 1}
  scenarios: [{set: {payload: 0}}, {set: {payload: 2.5}}, {set: {payload: 5}}]
pso: {particles: 20, iterations: 100, w: [0.9, 0.4], c1: 2.0, c2: 2.0, vmax: 0.2, seed: 1}
