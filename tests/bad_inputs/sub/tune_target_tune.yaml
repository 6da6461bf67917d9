# A valid tune spec of tune_target.yaml, for the studies of study/ to name.
diagram: tune_target.yaml
tunables:
  - {name: kp, lower: 0.5, upper: 10}
objective:
  terms:
    - {metric: mse, scope: s, columns: [y], ref: [r]}
