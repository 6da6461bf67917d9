# The paper's experiment on a real PUMA 560 (`make demo`, second study): drive limits, sampled control at 1 kHz
# with a one-sample computation delay, encoder angles and an estimated rate, and a plant the controller does not
# know exactly. PSO tunes PID, SMC and ISMC over uncertainty scenarios; the result is bracketed by what physics
# allows: a certified lower bound of the MSE and the best open-loop torque profile PSO finds.
#   blocksim study diagrams/puma560/real_arm_study.yaml            full budget
#   blocksim study diagrams/puma560/real_arm_study.yaml --quick    the short budget of `quick:`
study: real_arm
title: "The real PUMA 560: PID, SMC and ISMC tuned by PSO under drive limits, sampling, sensors and uncertainty"
setup: |
  The experiment is the paper study's: a 1 rad step at t = 0 on each of the first three joints from q = 0, wrist
  locked at zero, 10 s, the plant integrated with rk4 at 1 ms, MSE over the 10 001 samples logged every 1 ms
  (eq. 50). What makes the arm real (`diagrams/puma560/real_arm/`):
  - **Drives.** The plant applies at most 97.6 / 186.4 / 89.4 N m on joints 1–3 (`tau_max` in
    `diagrams/robots/puma560.yaml`, values widely used with the Robotics Toolbox model); the torque figures and
    the peak torques are what the drives applied.
  - **Sampled control.** Every controller runs at 1 kHz (zero-order hold) and its torque reaches the drives one
    sample later (computation delay).
  - **Sensors.** The controller reads the motor encoders (an assumed 1000-line quadrature encoder per motor:
    2π/(4000·G) rad at the joint, 2.5e-5 rad on joint 1), never the true angle; the rate is a filtered
    difference of the encoder angles through a first-order filter whose time constant PSO tunes, never the true q̇.
  - **Uncertainty.** The controller's model is the nominal arm. The tuning scenarios are what it does not know:
    the nominal arm; 5 kg at the tool with drive friction +30 % and a 10 N m torque step on every joint at
    t = 5 s; 2.5 kg with friction −30 %. The tables are from the tuned diagrams on the nominal arm; the
    robustness table runs every combination of 0 / 2.5 / 5 kg, friction ×0.7 / 1 / 1.3 and the disturbance.
  - **Anti-windup.** PID and ISMC hold their integral per joint while the output is saturated and integrating
    would push further (clamping).
  - **The objective** (`real_arm/*_tune.yaml`): the mean over the scenarios of the paper's MSE plus 1e-4 ×
    torque reversals per second (chattering) plus 1e-5 × RMS torque (effort) plus the final error |e(10 s)| plus 5e-4 × the overshoot in %, each the mean over the joints. The rate filter's time constant is tuned with the gains.
    SMC keeps the paper's sign switching (φ = 0): its chattering is what ISMC is compared against.
links: 3
# The paper's Tables 2-4 beside ours, though its arm has no drive limits: what the limits cost.
reference: {file: paper_tables.csv, label: paper, tables: [Table 2, Table 3, Table 4]}
controllers:
  - {name: PID-PSO,  id: pid,  tune: real_arm/pid_tune.yaml,  diagram: real_arm/pid.yaml,  sweep: real_arm/pid_sweep.yaml}
  - {name: SMC-PSO,  id: smc,  tune: real_arm/smc_tune.yaml,  diagram: real_arm/smc.yaml,  sweep: real_arm/smc_sweep.yaml}
  - {name: ISMC-PSO, id: ismc, tune: real_arm/ismc_tune.yaml, diagram: real_arm/ismc.yaml, sweep: real_arm/ismc_sweep.yaml}
yardsticks:
  - {name: open loop, id: open_loop, role: open_loop, tune: real_arm/open_loop_tune.yaml, diagram: real_arm/open_loop.yaml}
signals:
  position: {file: joints.csv, column: "q{i}", reference: "q{i}_ref"}
  torque:   {file: torque.csv, column: "tau{i}"}
  error:    {file: error.csv,  column: "e{i}"}
torque_limit: [97.6, 186.4, 89.4]
chattering: {threshold: 1.0}
lower_bound:
  model: ../robots/puma560.yaml
  joints: 3
  step: 1.0
  t_end: 10
  dt: 0.001
  # The motion's box: every run below stays inside it (the report gives the largest |q'| reached).
  q_lo: [-0.3, -0.3, -0.3]
  q_hi: [1.5, 1.5, 1.5]
  qd_max: [12, 12, 12]
  grid: 5
# The Cartesian variant of Figure 3: a step of the tool point (from its place at q = 0 to its place at
# q = (0.3, -0.3, -0.3)) through inverse kinematics, each tuned controller, the plant and forward kinematics.
cartesian: {diagram: "real_arm/cartesian_{id}.yaml", file: tool.csv, columns: [x, y, z], reference: [x_ref, y_ref, z_ref]}
# Each tuned controller following a smooth reference instead of the step: a jtraj quintic of the same 1 rad in
# 2 s, its velocity (and, for SMC and ISMC, acceleration) fed forward, on the nominal arm without disturbance.
tracking:
  diagram: "real_arm/tracking_{id}.yaml"
  # No y label: the panels' fixed left margin holds tick labels such as -0.005 and no more.
  figure: {file: tracking_error.png, title: "Tracking a 2 s quintic: errors e = q_d - q (rad)"}
# Each linear controller's joint loops, opened at the drive torque (after the computation delay), about the start
# pose (q = 0, the reference held there, just after the first samples) and the end pose (the state at 10 s).
margins:
  loop: compute.y
  # The linear model leaves out what has no derivative: the encoders' rounding (quantisation, treated as
  # noise), and the drives' stick-slip mode (the branch taken: viscous friction). At both poses no drive
  # saturates, so the limits ideal: true also drops do not act.
  set: ["plant/arm.ideal=true", "plant/arm.stick_slip=false"]
  poses:
    - {name: start, at: 0.005, set: ["ref.final=[0, 0, 0]"]}
    - {name: end, at: 10}
  controllers: [PID-PSO, ISMC-PSO]
  figure: {file: margins_bode.png, title: "Loop transfer L of each joint, opened at the drive torque"}
notes:
  margins: |
    **What each law is, linearised.** PID is linear as it stands (its integral clamp does not act away from the
    limits). ISMC inside its boundary layer (|s| < φ, sw(s) = s/φ; the tuned φ is about 1.5, and at rest a
    torque error d leaves s = φ d/K, inside the layer while |d| < K, 25–32 N m as tuned) is linear too: about a pose at rest, δτ = −M̂(q₀)(2Λ δė + Λ² δe) − (K/φ)(δė + 2Λ δe + Λ² ∫δe) + the
    slopes of ĝ and F̂ — a PID per joint with K_p = M̂Λ² + 2ΛK/φ, K_d = 2M̂Λ + K/φ, K_i = Λ²K/φ (the M̂ terms couple
    the joints), on the estimated rate. SMC is left out: it keeps the paper's sign switching (φ = 0), so it has
    no linear region at all — about s = 0 it is a relay whose small-signal gain is unbounded, and gain and
    phase margins are not defined for it (its linearisation by differences would report a loop gain of zero or
    of 1/h, either meaningless). The delay margin is the extra loop delay, on top of the one-sample computation
    delay already in the loop, that would bring the joint to the edge of instability; the last column is the
    closed loop's slowest pole (< 1: stable; the integrators' poles lie just inside the unit circle).
robustness:
  terms: [mse, overshoot, final_error, peak_torque, reversals]
  labels: {payload: "payload (kg)", friction_scale: "friction ×", dist: "disturbance (N m)", mse: MSE,
           overshoot: "overshoot %", final_error: "final error", peak_torque: "peak torque (N m)",
           reversals: "reversals/s"}
figures:
  step:   {ylabel: "q{i} [rad]", xrange: [0, 1.5]}
  torque: {controllers: [SMC-PSO, ISMC-PSO], xrange: [0, 1], title: "Figure 6: applied torques in the first second",
           ylabel: "tau{i} [N m]"}
  error:  {ylabel: "|e{i}| [rad]"}
  convergence: {ylabel: "objective"}
  diagrams:
    - {diagram: real_arm/open_loop.yaml, file: fig2_plant.svg, caption: "the real plant, driven open loop"}
    - {diagram: real_arm/pid.yaml,       file: fig3_pid.svg,   caption: "PID, sampled"}
    - {diagram: real_arm/ismc.yaml,      file: fig4_ismc.svg,  caption: "ISMC, sampled"}
    - {diagram: real_arm/smc.yaml,       file: smc.svg,        caption: "SMC, sampled"}
quick: {particles: 4, iterations: 2}
