# lower_bound's t_end is shorter than its default dt (1 ms), and dt is not written: the message used to point at
# the missing dt and escaped as a YAML error ("invalid node"), exit 1.
controllers:
  - {name: P, id: p, tune: ../sub/tune_target_tune.yaml, diagram: ../sub/tune_target.yaml}
signals:
  position: {file: s.csv, column: y, reference: r}
  torque: {file: s.csv, column: y}
lower_bound:
  model: ../../../diagrams/robots/puma560.yaml
  t_end: 0.0001
  q_lo: [0]
  q_hi: [1]
  qd_max: [2]
