# The tuned loop over masses it was not tuned for.
diagram: pd.yaml
objective:
  terms:
    - {name: mse, metric: mse, scope: resp, columns: [x1], ref: [x1_ref]}
    - {name: peak_force, metric: peak, scope: force, columns: [f1], weight: 0}
sweep: {grid: {m: [0.5, 1, 2]}}
