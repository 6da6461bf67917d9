# early_stop takes true or false (YAML 1.1 words like yes are not accepted: one spelling, no surprises).
diagram: ../sub/tune_target.yaml
tunables:
  - {name: kp, lower: 1, upper: 10}
objective:
  terms:
    - {metric: mse, scope: s, columns: [y], ref: [r]}
run: {early_stop: yes}
