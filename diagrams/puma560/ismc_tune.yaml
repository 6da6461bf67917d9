# PSO tuning of the ISMC (K, mu) with the paper's settings: 20 particles, 100 iterations, c1 = c2 = 2,
# inertia weight falling linearly from 0.9 to 0.4 (set `w: 0.5` for the paper's constant weight).
# Objective: mean square joint error of the three 1 rad steps (the paper's eq. 50), sampled every 1 ms.
diagram: ismc.yaml
tunables:
  - {name: K,  lower: 0.1, upper: 200}
  - {name: mu, lower: 0.1, upper: 100, scale: log}
objective:
  terms:
    - {metric: mse, scope: joints, columns: [q1, q2, q3], ref: [q1_ref, q2_ref, q3_ref], weight: 1}
    # A tie-breaker, not a design term. On this arm the controller's model is the plant, so s stays at rounding
    # level and K does not enter the response: the MSE is flat in K to 1e-5 of itself, and which K wins would be
    # decided by rounding. Above K ~ 100 the boundary-layer loop (rate K / (phi M)) is faster than rk4 at 1 ms
    # can follow, and the torque shakes between +-K (numerical, not physical). 1e-8 per torque reversal per
    # second (mean over the joints) makes that lose to any smooth K, while changing no MSE ranking above 1e-6.
    - {metric: reversals, scope: torque, columns: [tau1, tau2, tau3], weight: 1.0e-8}
pso: {particles: 20, iterations: 100, w: [0.9, 0.4], c1: 2.0, c2: 2.0, vmax: 0.2, seed: 1}
