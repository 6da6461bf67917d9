# Robustness of the tuned SMC (the paper's future work): payloads of 0 to 5 kg that the controller does not
# know, with the torque disturbance of smc_robust.yaml (noise, and a 5 N m step at t = 5 s). Run it with the
# tuned gains:  blocksim sweep diagrams/puma560/smc_robust_sweep.yaml --params out/paper/smc/best.yaml
# (make demo does). One row per payload in sweep.csv; each metric is the mean over the three joints.
diagram: smc_robust.yaml
objective:
  terms:
    - {name: mse,         metric: mse,         scope: joints, columns: [q1, q2, q3], ref: [q1_ref, q2_ref, q3_ref]}
    - {name: overshoot,   metric: overshoot,   scope: joints, columns: [q1, q2, q3], ref: [q1_ref, q2_ref, q3_ref], weight: 0}
    - {name: final_error, metric: final_error, scope: joints, columns: [q1, q2, q3], ref: [q1_ref, q2_ref, q3_ref], weight: 0}
    - {name: peak_torque, metric: peak,        scope: torque, columns: [tau1, tau2, tau3], weight: 0}
sweep: {grid: {payload: [0, 1, 2, 3, 4, 5]}}
