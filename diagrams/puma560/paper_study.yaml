# The paper's whole experiment (`make demo`): PSO tunes PID, SMC and ISMC on the PUMA 560 (first three links),
# the tuned diagrams are run, measured and swept over unknown payloads, and out/paper/ gets metrics.csv,
# report.md beside the paper's Tables 2-4, and Figures 2-8.
#   blocksim study diagrams/puma560/paper_study.yaml            the paper's budget (20 particles x 100 iterations)
#   blocksim study diagrams/puma560/paper_study.yaml --quick    the short budget of `quick:` (the acceptance test)
# The format is in the README ("Studies: `blocksim study`").
study: paper
title: "PUMA 560: PID, SMC and ISMC tuned by PSO — our results beside the paper's"
setup: |
  Set-up (the paper leaves these out; these are ours): a 1 rad step at t = 0 on each of the first three joints from
  q = 0, wrist locked at zero; 10 s horizon; rk4 at 1 ms; MSE over the 10 001 samples logged every 1 ms (eq. 50).
  Plant: the PUMA 560 of `diagrams/robots/puma560.yaml` (Armstrong/Corke consensus data) with motor inertia and
  viscous + Coulomb friction, no torque limits (the paper states none). As in the paper's study, the model-based
  controllers (SMC, ISMC) know the arm's model; what they do not know is tested in the robustness section below.
  ISMC starts on its sliding surface (`start_on_surface`: Utkin's integral sliding mode, no reaching phase); SMC
  switches with sign(s) as the paper's does; PID is the paper's eq. 19 with the derivative read from the measured
  velocity (no impulse at the step). PSO: 20 particles, 100 iterations, c1 = c2 = 2, inertia weight 0.9 → 0.4, seed 1,
  objective = mean MSE of the three joints; search ranges in `diagrams/puma560/*_tune.yaml` (K 0.1–200, μ 0.1–100,
  Kp 1–3000, Ki 0.01–1000, Kd 0.1–300). Metrics follow MATLAB's `stepinfo`: rise 10→90 %, settling within 2 %,
  overshoot in % of the step; "final error" is |e(t_end)| (the paper's "actual error").
links: 3
reference: {file: paper_tables.csv, label: paper, tables: [Table 2, Table 3, Table 4]}
controllers:
  - {name: PID-PSO,  id: pid,  tune: pid_tune.yaml,  diagram: pid.yaml,  sweep: pid_robust_sweep.yaml}
  - {name: SMC-PSO,  id: smc,  tune: smc_tune.yaml,  diagram: smc.yaml,  sweep: smc_robust_sweep.yaml}
  - {name: ISMC-PSO, id: ismc, tune: ismc_tune.yaml, diagram: ismc.yaml, sweep: ismc_robust_sweep.yaml}
signals:
  position: {file: joints.csv, column: "q{i}", reference: "q{i}_ref"}
  torque:   {file: torque.csv, column: "tau{i}"}
  error:    {file: error.csv,  column: "e{i}"}
chattering: {threshold: 1.0}   # N m: a reversal counts once the torque is back 1 N m from its last extreme
robustness:
  terms: [mse, overshoot, final_error]
  labels: {payload: "payload (kg)", mse: MSE, overshoot: "overshoot %", final_error: "final error"}
figures:
  # One picture per quantity, one panel per link. The step responses: the whole 10 s, and beside them the
  # first second, where the transient is.
  step:   {ylabel: "q{i} [rad]", xrange: [0, 1]}
  # The first second, at the scale of the switching gain: an unlimited model-based controller opens with a
  # spike of kN m that would flatten everything else.
  torque: {controllers: [SMC-PSO, ISMC-PSO], xrange: [0, 1], yrange: [-600, 600],
           title: "Figure 6: joint torques in the first second (clipped at ±600 N m)", ylabel: "tau{i} [N m]"}
  error:  {ylabel: "|e{i}| [rad]"}
  convergence: {ylabel: "objective (mean MSE of the joints)"}
  diagrams:
    - {diagram: plant_open_loop.yaml, file: fig2_plant.svg, caption: "Figure 2, plant"}
    - {diagram: pid.yaml,             file: fig3_pid.svg,   caption: "Figure 3, PID"}
    - {diagram: ismc.yaml,            file: fig4_ismc.svg,  caption: "Figure 4, ISMC"}
    - {diagram: smc.yaml,             file: smc.svg,        caption: "SMC (the paper draws no figure of it)"}
quick: {particles: 4, iterations: 2}
notes:
  parameters: |
    The paper reports a best fitness of 4.4876e-6 for ISMC-PSO without saying over what it is measured.
  ordering: |
    At the full budget SMC switches in a burst while it reaches its surface (Figure 6, around 0.15 s) and then
    holds one sign, because the plant's Coulomb friction stops the arm with s just off zero; ISMC, on its surface
    from the start, does not switch. The contrast is the paper's, but far shorter than its Figure 6 shows.
  robustness: |
    The tuned gains on `diagrams/puma560/*_robust.yaml`: a payload of 0–5 kg at the tool that the controller does
    not know, band-limited torque noise and a 5 N m step disturbance at t = 5 s (the sweeps
    `*_robust_sweep.yaml`; each value is the mean over the three joints).

    The final error here is measured at t = 10 s, 5 s after the disturbance step; nominally it is zero for SMC
    and ISMC. A switching gain K that the nominal tuning cannot see (on the exact model ISMC never leaves its
    surface, so K does not change its MSE) is what rejects the unknown load: tuning over payload scenarios
    (`objective: scenarios` in a tune spec) is how to make PSO see it.
  end: |
    ## Reasons that apply

    The paper does not state its step size, horizon, sampling, search ranges or torque limits, so its rows and
    ours measure the same criteria on possibly different experiments. A 1 rad step with no torque limit rewards
    high gains: PSO drives the gains to the top of their ranges (⚠ in the parameter tables), which shortens rise
    and settling times far below the paper's, at peak torques (see the tables) far beyond the PUMA 560's drives
    (about 97.6, 186.4 and 89.4 N m on joints 1–3): like the paper's, these are results for an idealised arm.
    Where PID is worse the cause is structural: a linear PID on a coupled nonlinear arm with gravity trades
    overshoot against rise time, and the MSE objective prefers a fast rise with some overshoot; its integral
    removes the gravity offset only slowly.
