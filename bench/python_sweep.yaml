# bench/python_overhead.py: run_many of these 1000 PUMA runs (pid.yaml, 1 s each) against `blocksim sweep`
# of this file. The zero-weight terms make the sweep record the same three scopes run_many records.
diagram: ../diagrams/puma560/pid.yaml
objective:
  terms:
    - {name: mse, metric: mse, scope: joints, columns: [q1, q2, q3], ref: [q1_ref, q2_ref, q3_ref]}
    - {name: peak_torque, metric: peak, scope: torque, columns: [tau1], weight: 0}
    - {name: peak_error, metric: peak, scope: error, columns: [e1], weight: 0}
run: {t_end: 1.0}
sweep:
  grid:
    ctrl.kp[0]: [100, 120, 140, 160, 180, 200, 220, 240, 260, 280, 300, 320, 340, 360, 380, 400, 420, 440, 460,
                 480, 500, 520, 540, 560, 580, 600, 620, 640, 660, 680, 700, 720, 740, 760, 780, 800, 820, 840,
                 860, 880]
    ctrl.kd[0]: [10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30, 32, 34, 36, 38, 40, 42, 44, 46, 48, 50, 52, 54, 56,
                 58]
