study: small
title: A PD loop on a mass
setup: A unit step at t = 0, rk4 at 5 ms, 4 s.
links: 1
reference: {file: textbook.csv, label: textbook}   # controller,link,overshoot_pct,mse
controllers:
  - {name: PD, id: pd, tune: tune.yaml, diagram: pd.yaml, sweep: sweep.yaml}
signals:
  position: {file: resp.csv, column: "x{i}", reference: "x{i}_ref"}
  torque:   {file: force.csv, column: "f{i}"}
torque_limit: [3]
figures: {step: {ylabel: "x [m]"}, diagrams: [{diagram: pd.yaml, file: pd.svg, caption: the loop}]}
quick: {particles: 3, iterations: 2}
notes: {end: "The force limit is exceeded at the step: a saturation block would be the next study."}
