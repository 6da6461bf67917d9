# The tuned ismc gains on the real arm over every combination of what the controller does not know: payloads of
# 0 / 2.5 / 5 kg, drive friction -30 % / nominal / +30 %, and no disturbance or a 10 N m step on every joint at
# t = 5 s. 10 s runs; each value is the mean over the three joints.
diagram: ismc.yaml
objective:
  terms:
    - {name: mse,         metric: mse,         scope: joints, columns: [q1, q2, q3], ref: [q1_ref, q2_ref, q3_ref]}
    - {name: overshoot,   metric: overshoot,   scope: joints, columns: [q1, q2, q3], ref: [q1_ref, q2_ref, q3_ref], weight: 0}
    - {name: final_error, metric: final_error, scope: joints, columns: [q1, q2, q3], ref: [q1_ref, q2_ref, q3_ref], weight: 0}
    - {name: peak_torque, metric: peak,        scope: torque, columns: [tau1, tau2, tau3], weight: 0}
    - {name: reversals,   metric: reversals,   scope: torque, columns: [tau1, tau2, tau3], weight: 0}
sweep: {grid: {payload: [0, 2.5, 5], friction_scale: [0.7, 1.0, 1.3], dist: [0, 10]}}
