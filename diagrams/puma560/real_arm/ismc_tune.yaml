# ISMC on the real arm: per joint Lambda_i (lambda) and K_i (k), and the boundary layer phi.
diagram: ismc.yaml
tunables:
  - {name: "ctrl.lambda[0]", lower: 1, upper: 200, scale: log}
  - {name: "ctrl.lambda[1]", lower: 1, upper: 200, scale: log}
  - {name: "ctrl.lambda[2]", lower: 1, upper: 200, scale: log}
  - {name: "ctrl.k[0]", lower: 0.1, upper: 500, scale: log}
  - {name: "ctrl.k[1]", lower: 0.1, upper: 500, scale: log}
  - {name: "ctrl.k[2]", lower: 0.1, upper: 500, scale: log}
  - {name: ctrl.phi, lower: 0.001, upper: 10, scale: log}
objective:
  # The paper's MSE (eq. 50) of the three joints, plus what a designer also pays for (weights in the README):
  #  - chattering: torque reversals per second (a reversal counts once the torque has come back 1 N m), mean
  #    over the joints, weight 1e-5: 100 reversals/s costs 1e-3, about a tenth of a good MSE, so a gain that buys
  #    a little MSE with a lot of switching is not worth it;
  #  - effort: the root mean square of the applied torque (N m), mean over the joints, weight 1e-5: 40 N m costs
  #    4e-4;
  #  - the final error |e(t_end)| (rad), mean over the joints, weight 1: an arm that creeps or sticks off target
  #    after the step (Coulomb friction) pays for it although its MSE hardly shows it.
  terms:
    - {metric: mse, scope: joints, columns: [q1, q2, q3], ref: [q1_ref, q2_ref, q3_ref], weight: 1}
    - {metric: reversals, scope: torque, columns: [tau1, tau2, tau3], weight: 1.0e-5}
    - {metric: rms, scope: torque, columns: [tau1, tau2, tau3], weight: 1.0e-5}
    - {metric: final_error, scope: joints, columns: [q1, q2, q3], ref: [q1_ref, q2_ref, q3_ref], weight: 1}
  # What the controller does not know: payloads of 0 / 2.5 / 5 kg, drive friction -30 % / +30 %, a 10 N m
  # torque step on every joint at t = 2 s.
  scenarios:
    - {set: {payload: 0}}
    - {set: {payload: 5, dist: 10}}
    - {set: {payload: 2.5, friction_scale: 0.7}}
    - {set: {friction_scale: 1.3, dist: 10}}
pso: {particles: 20, iterations: 100, w: [0.9, 0.4], c1: 2.0, c2: 2.0, vmax: 0.2, seed: 1}
# The response is over within about a second and the disturbance comes at 2 s: 4 s of each run are tuned on.
run: {t_end: 4}
