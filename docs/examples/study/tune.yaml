# PSO over the PD gains of pd.yaml, minimising the MSE of the step response.
diagram: pd.yaml
tunables:
  - {name: kp, lower: 1, upper: 25}
  - {name: kd, lower: 0.5, upper: 20, scale: log}
objective:
  terms: [{metric: mse, scope: resp, columns: [x1], ref: [x1_ref]}]
pso: {particles: 10, iterations: 20, seed: 2}
