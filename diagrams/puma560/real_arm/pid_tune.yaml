# PID on the real arm: kp, ki, kd per joint (9 gains).
diagram: pid.yaml
tunables:
  # The rate estimate's filter: a longer time constant quiets the encoder noise and lags the rate.
  - {name: vel.tau, lower: 0.0002, upper: 0.2, scale: log}
  - {name: "ctrl.kp[0]", lower: 1, upper: 20000, scale: log}
  - {name: "ctrl.kp[1]", lower: 1, upper: 20000, scale: log}
  - {name: "ctrl.kp[2]", lower: 1, upper: 20000, scale: log}
  - {name: "ctrl.ki[0]", lower: 0.1, upper: 50000, scale: log}
  - {name: "ctrl.ki[1]", lower: 0.1, upper: 50000, scale: log}
  - {name: "ctrl.ki[2]", lower: 0.1, upper: 50000, scale: log}
  - {name: "ctrl.kd[0]", lower: 0.1, upper: 2000, scale: log}
  - {name: "ctrl.kd[1]", lower: 0.1, upper: 2000, scale: log}
  - {name: "ctrl.kd[2]", lower: 0.1, upper: 2000, scale: log}
objective:
  # The paper's MSE (eq. 50) of the three joints, plus what a designer also pays for (weights in the README):
  #  - chattering: torque reversals per second (a reversal counts once the torque has come back 1 N m), mean
  #    over the joints, weight 1e-4: 100 reversals/s costs 0.01, as much as a good MSE, so a gain or a filter that
  #    buys a little MSE with a torque that shakes the drives is not worth it;
  #  - effort: the root mean square of the applied torque (N m), mean over the joints, weight 1e-5: 40 N m costs
  #    4e-4;
  #  - the final error |e(10 s)| (rad), mean over the joints, weight 1: an arm that creeps or sticks off target
  #    after the step (Coulomb friction) pays for it although its MSE hardly shows it;
  #  - the overshoot (% of the step), mean over the joints, weight 5e-4: 10 % costs 5e-3, so a faster rise that
  #    overshoots is weighed against it, as a designer would.
  terms:
    - {metric: mse, scope: joints, columns: [q1, q2, q3], ref: [q1_ref, q2_ref, q3_ref], weight: 1}
    - {metric: reversals, scope: torque, columns: [tau1, tau2, tau3], weight: 1.0e-4}
    - {metric: rms, scope: torque, columns: [tau1, tau2, tau3], weight: 1.0e-5}
    - {metric: final_error, scope: joints, columns: [q1, q2, q3], ref: [q1_ref, q2_ref, q3_ref], weight: 1}
    - {metric: overshoot, scope: joints, columns: [q1, q2, q3], ref: [q1_ref, q2_ref, q3_ref], weight: 5.0e-4}
  # What the controller does not know: the nominal arm, then payloads of 5 / 2.5 kg, drive friction +30 % / -30 %
  # and a 10 N m torque step on every joint at t = 5 s.
  scenarios:
    - {set: {payload: 0}}
    - {set: {payload: 5, friction_scale: 1.3, dist: 10}}
    - {set: {payload: 2.5, friction_scale: 0.7}}
pso: {particles: 20, iterations: 100, w: [0.9, 0.4], c1: 2.0, c2: 2.0, vmax: 0.2, seed: 1}
# The whole 10 s of every run: a limit cycle of stick-slip against Coulomb friction may start seconds after the
# step (a 4 s horizon missed one that began at 5 s), and the final error is read at 10 s.
