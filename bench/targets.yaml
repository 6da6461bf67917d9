# The published benchmark figures and their targets, in one place. scripts/bench.sh and scripts/mpi_bench.sh
# run the benchmarks into out/bench/; bin/bench_report (bench/report/) reads this file and those outputs and
# prints one Markdown table per section, which is the README's performance table.
#
# A section: name (for --section), title, the headings of the value and (optional) baseline columns, defaults
# for its measures, digits, figures. A figure: its text, a value and optionally a baseline (ratio = value /
# baseline), each a benchmark name or a map of file, benchmark, key, best (the section's defaults fill in the
# rest); target: "OP NUMBER" on the value or "ratio OP NUMBER" on the ratio (OP: <=, >=, <, >), or a list of
# them; note: text shown after the target.
#
# file: a Google Benchmark JSON file in out/bench/ (bench.sh writes step_alloc.json and mpi_bench.sh
# mpi_bench.json in the same shape: {"benchmarks": [{"name": ..., KEY: number}, ...]}, one entry per run).
# best: how the repetitions of a benchmark (--benchmark_repetitions, or the runs of a script) become one
# figure. Times take the min and rates (real-time factors, evaluations/s) the max: a shared machine's
# disturbances only ever add time, so the least disturbed run is the one closest to what the code costs.
# The engine / hand-written ratio takes the median: it is a quotient of two disturbed times, which a
# disturbance moves either way, so its best would be the luckiest disturbance, not the least disturbed run.
sections:
  - name: dynamics
    title: Robot dynamics per call (CPU ns)
    value: generated
    baseline: generic
    defaults: {file: robot_dynamics_bench.json, key: cpu_time, best: min}
    digits: 0
    figures:
      - {figure: "rne, 3 joints", value: "BM_rne/joints:3/generated:1", baseline: "BM_rne/joints:3/generated:0"}
      - {figure: "rne, 6 joints", value: "BM_rne/joints:6/generated:1", baseline: "BM_rne/joints:6/generated:0"}
      - {figure: "inertia, 3 joints", value: "BM_inertia/joints:3/generated:1",
         baseline: "BM_inertia/joints:3/generated:0"}
      - {figure: "inertia, 6 joints", value: "BM_inertia/joints:6/generated:1",
         baseline: "BM_inertia/joints:6/generated:0"}
      - {figure: "fdyn, 3 joints", value: "BM_fdyn/joints:3/generated:1", baseline: "BM_fdyn/joints:3/generated:0"}
      - {figure: "fdyn, 6 joints", value: "BM_fdyn/joints:6/generated:1", baseline: "BM_fdyn/joints:6/generated:0",
         target: "ratio <= 0.3"}
      - {figure: "controller_terms, 3 joints", value: "BM_controller_terms/joints:3/generated:1",
         baseline: "BM_controller_terms/joints:3/generated:0"}
      - {figure: "controller_terms, 6 joints", value: "BM_controller_terms/joints:6/generated:1",
         baseline: "BM_controller_terms/joints:6/generated:0", target: "ratio <= 0.4"}
      - {figure: "controller_and_plant, 3 joints", value: "BM_controller_and_plant/joints:3/generated:1",
         baseline: "BM_controller_and_plant/joints:3/generated:0"}
      - {figure: "controller_and_plant, 6 joints", value: "BM_controller_and_plant/joints:6/generated:1",
         baseline: "BM_controller_and_plant/joints:6/generated:0"}
      - {figure: "fkine, 3 joints", value: "BM_fkine/joints:3/generated:1", baseline: "BM_fkine/joints:3/generated:0"}
      - {figure: "fkine, 6 joints", value: "BM_fkine/joints:6/generated:1", baseline: "BM_fkine/joints:6/generated:0"}

  - name: simulations
    title: Simulations (engine_overhead_bench; real-time factors in x)
    value: generated
    baseline: generic
    defaults: {file: engine_overhead_bench.json, key: rtf, best: max}
    digits: 0
    figures:
      # Each repetition is itself the best of 5 alternating pairs of runs (bench/engine_overhead_bench.cpp).
      - figure: "engine / hand-written, ISMC 6-joint rk4 1 ms 10 s"
        value: {benchmark: "BM_engine_over_hand/generated:1/iterations:1", key: ratio, best: median}
        target: "<= 1.1"
        digits: 3
      - figure: "engine / hand-written, generic kernels"
        value: {benchmark: "BM_engine_over_hand/generated:0/iterations:1", key: ratio, best: median}
        digits: 3
      - {figure: "hand-written loop, ISMC 6-joint", value: "BM_hand_ismc_6dof/generated:1",
         baseline: "BM_hand_ismc_6dof/generated:0", note: reference}
      - {figure: "ismc_6dof_sampled.yaml, 1 kHz", value: "BM_engine/ismc_6dof_sampled/generated:1",
         baseline: "BM_engine/ismc_6dof_sampled/generated:0", target: ">= 1000"}
      - {figure: "ismc_6dof.yaml", value: "BM_engine/ismc_6dof/generated:1",
         baseline: "BM_engine/ismc_6dof/generated:0", target: ">= 500"}
      - {figure: "pid.yaml, 3-link", value: "BM_engine/pid_3link/generated:1",
         baseline: "BM_engine/pid_3link/generated:0", target: ">= 2000"}
      - {figure: "smc.yaml, 3-link", value: "BM_engine/smc_3link/generated:1",
         baseline: "BM_engine/smc_3link/generated:0", target: ">= 2000"}
      - {figure: "ismc.yaml, 3-link", value: "BM_engine/ismc_3link/generated:1",
         baseline: "BM_engine/ismc_3link/generated:0", target: ">= 2000"}

  # Targets: 2.5 x what the same tuning managed before the generated dynamics (52.9 / 93.5 evaluations/s).
  - name: tuning
    title: Tuning throughput (tune_throughput_bench, ismc_tune.yaml; evaluations/s)
    value: evaluations/s
    baseline: 1 thread
    defaults: {file: tune_throughput_bench.json, key: items_per_second, best: max}
    digits: 1
    figures:
      - {figure: "1 thread", value: "evaluations/puma_ismc/1/real_time", target: ">= 132", note: "2.5 x 52.9"}
      - {figure: "2 threads", value: "evaluations/puma_ismc/2/real_time", baseline: "evaluations/puma_ismc/1/real_time",
         target: [">= 234", "ratio >= 1.8"], note: "234 = 2.5 x 93.5"}

  # The bouncing ball to just past its 50th impact against its free fall over the same time; the real arm
  # (real_arm/pid.yaml) with the plant's friction events against friction off (10 s), and stick_slip: false,
  # which chatters about zero rate, against the events (200 ms).
  - name: events
    title: Events (events_bench, dopri5 unless said; CPU time)
    value: with events
    baseline: without events
    defaults: {file: events_bench.json, key: cpu_time, best: min}
    digits: 1
    figures:
      - {figure: "bouncing ball, 50 impacts, dopri5 (us; without: free fall)", value: "BM_ball/dopri5_events",
         baseline: "BM_ball/dopri5_free_fall"}
      - {figure: "bouncing ball, 50 impacts, bdf (us; without: free fall)", value: "BM_ball/bdf_events",
         baseline: "BM_ball/bdf_free_fall"}
      - {figure: "real arm PID, 10 s (ms; without: friction off)", value: "BM_real_arm/dopri5_friction_events",
         baseline: "BM_real_arm/dopri5_friction_off"}
      - {figure: "real arm PID, 200 ms, stick_slip false (ms; without: the friction events)",
         value: "BM_real_arm/dopri5_sign_friction_200ms", baseline: "BM_real_arm/dopri5_friction_events_200ms"}

  # step_alloc.json: bench.sh's record of alloc_tests --gtest_filter='StepAllocation.*' ("[ alloc ] ..." lines).
  - name: design
    title: Linearisation (linearize_bench; the 6-joint ISMC diagram at its pose at t = 0.5 s, torque to angles, loop opened)
    value: linearize
    baseline: central differences
    defaults: {file: linearize_bench.json, key: cpu_time, best: min}
    digits: 2
    figures:
      - {figure: "time per linearisation (ms)", value: "BM_linearize_ismc6", target: "<= 5"}
      - {figure: "diagram evaluations per linearisation (baseline: 2 (n_x + n_u) + 1)",
         value: {benchmark: "BM_linearize_ismc6", key: evaluations, best: max},
         baseline: {benchmark: "BM_linearize_ismc6", key: central_differences, best: max}, target: "ratio <= 1"}

  - name: allocations
    title: Heap allocations in the steps after the first (alloc_tests, StepAllocation)
    value: allocations
    defaults: {file: step_alloc.json, key: allocations, best: max}
    digits: 0
    figures:
      - {figure: "ismc.yaml", value: "ismc.yaml", target: "<= 0"}
      - {figure: "ismc_6dof.yaml", value: "ismc_6dof.yaml", target: "<= 0"}
      - {figure: "ismc.yaml streaming its scopes", value: "ismc.yaml streaming its scopes", target: "<= 0"}

  # mpi_bench.json: scripts/mpi_bench.sh's runs of a real `blocksim tune` (its summary line's evaluations/s),
  # one entry per run.
  - name: mpi
    title: MPI tuning throughput (scripts/mpi_bench.sh; evaluations/s)
    value: evaluations/s
    baseline: 1 process x 1 thread
    defaults: {file: mpi_bench.json, key: evaluations_per_s, best: max}
    digits: 1
    figures:
      - {figure: "1 process x 1 thread", value: "1 process x 1 thread"}
      - {figure: "1 process x 2 threads", value: "1 process x 2 threads", baseline: "1 process x 1 thread"}
      - {figure: "mpirun -np 2, 1 thread per rank", value: "mpirun -np 2, 1 thread per rank",
         baseline: "1 process x 1 thread", target: "ratio >= 1.8"}

  # scripts/log_bench.sh: the 60 s six-joint ISMC as a whole `blocksim run` process, its three scopes written
  # as CSV (on the writer thread) against --no-scopes; runs per second of wall time, the best of the
  # alternating runs. The issue's target (25): recording costs at most a fifth of the run's speed.
  - name: logs
    title: Logging cost (scripts/log_bench.sh, ismc_6dof.yaml --t-end 60, whole process; runs/s)
    value: runs/s
    baseline: no scopes
    defaults: {file: log_bench.json, key: runs_per_s, best: max}
    digits: 2
    figures:
      - {figure: "no scopes", value: "no scopes"}
      - {figure: "CSV, 3 scopes at 1 ms", value: "csv", baseline: "no scopes", target: "ratio >= 0.8"}
      - {figure: "HDF5, the same", value: "h5", baseline: "no scopes", target: "ratio >= 0.9"}
      - {figure: "MAT-file v7.3, the same", value: "mat", baseline: "no scopes", target: "ratio >= 0.9"}

  # scripts/stiff_bench.sh's tables in out/bench/stiff/ (a header line, then rows; "-": not measured): CVODE
  # called directly (bench/cvode_plain.cpp), SciPy's solve_ivp (bench/scipy_stiff.py) and blocksim's bdf
  # (blocksim.txt: solve_ms, the best of 20 solves in one process; process_ms, the best whole `blocksim run`).
  # Each tool's solve_ms is already its best of several runs; a measure over several rows (where: the problem
  # only, so all of SciPy's methods) takes the fastest. scd: correct digits, the least over the states.
  - name: stiff
    title: Stiff solvers (scripts/stiff_bench.sh; solve ms, correct digits)
    value: value
    baseline: against
    defaults: {key: solve_ms, best: min}
    digits: 2
    figures:
      - figure: "ROBER: blocksim bdf against plain CVODE"
        value: {file: stiff/blocksim.txt, where: {problem: rober}}
        baseline: {file: stiff/cvode_plain.txt, where: {problem: rober}}
        target: "ratio <= 1.3"
        note: moonshot 1.1
      - figure: "ROBER: fastest SciPy against blocksim bdf"
        value: {file: stiff/scipy.txt, where: {problem: rober}}
        baseline: {file: stiff/blocksim.txt, where: {problem: rober}}
        target: "ratio >= 5"
      - figure: "ROBER: SciPy BDF against blocksim bdf"
        value: {file: stiff/scipy.txt, where: {problem: rober, method: BDF}}
        baseline: {file: stiff/blocksim.txt, where: {problem: rober}}
        target: "ratio >= 50"
      - figure: "ROBER: fastest SciPy against the whole blocksim run process"
        value: {file: stiff/scipy.txt, where: {problem: rober}}
        baseline: {file: stiff/blocksim.txt, where: {problem: rober}, key: process_ms}
        target: "ratio >= 2"
      - figure: "ROBER: correct digits, blocksim bdf against SciPy LSODA"
        value: {file: stiff/blocksim.txt, where: {problem: rober}, key: scd}
        baseline: {file: stiff/scipy.txt, where: {problem: rober, method: LSODA}, key: scd}
        target: "ratio >= 1"
      - figure: "ROBER: correct digits, blocksim bdf against SciPy BDF"
        value: {file: stiff/blocksim.txt, where: {problem: rober}, key: scd}
        baseline: {file: stiff/scipy.txt, where: {problem: rober, method: BDF}, key: scd}
        target: "ratio >= 1"
      - figure: "HIRES: blocksim bdf against plain CVODE"
        value: {file: stiff/blocksim.txt, where: {problem: hires}}
        baseline: {file: stiff/cvode_plain.txt, where: {problem: hires}}
        target: "ratio <= 1.3"
        note: moonshot 1.1
      - figure: "HIRES: fastest SciPy against blocksim bdf"
        value: {file: stiff/scipy.txt, where: {problem: hires}}
        baseline: {file: stiff/blocksim.txt, where: {problem: hires}}
        target: "ratio >= 5"
      - figure: "HIRES: SciPy BDF against blocksim bdf"
        value: {file: stiff/scipy.txt, where: {problem: hires, method: BDF}}
        baseline: {file: stiff/blocksim.txt, where: {problem: hires}}
        target: "ratio >= 50"
      - figure: "HIRES: fastest SciPy against the whole blocksim run process"
        value: {file: stiff/scipy.txt, where: {problem: hires}}
        baseline: {file: stiff/blocksim.txt, where: {problem: hires}, key: process_ms}
        target: "ratio >= 2"
      - figure: "HIRES: correct digits, blocksim bdf against SciPy LSODA"
        value: {file: stiff/blocksim.txt, where: {problem: hires}, key: scd}
        baseline: {file: stiff/scipy.txt, where: {problem: hires, method: LSODA}, key: scd}
        target: "ratio >= 1"
      - figure: "HIRES: correct digits, blocksim bdf against SciPy BDF"
        value: {file: stiff/blocksim.txt, where: {problem: hires}, key: scd}
        baseline: {file: stiff/scipy.txt, where: {problem: hires, method: BDF}, key: scd}
        target: "ratio >= 1"
      - figure: "VDPOL: blocksim bdf against plain CVODE"
        value: {file: stiff/blocksim.txt, where: {problem: vdpol}}
        baseline: {file: stiff/cvode_plain.txt, where: {problem: vdpol}}
        target: "ratio <= 1.3"
        note: moonshot 1.1
      - figure: "VDPOL: fastest SciPy against blocksim bdf"
        value: {file: stiff/scipy.txt, where: {problem: vdpol}}
        baseline: {file: stiff/blocksim.txt, where: {problem: vdpol}}
        target: "ratio >= 5"
      - figure: "VDPOL: SciPy BDF against blocksim bdf"
        value: {file: stiff/scipy.txt, where: {problem: vdpol, method: BDF}}
        baseline: {file: stiff/blocksim.txt, where: {problem: vdpol}}
        target: "ratio >= 50"
      - figure: "VDPOL: fastest SciPy against the whole blocksim run process"
        value: {file: stiff/scipy.txt, where: {problem: vdpol}}
        baseline: {file: stiff/blocksim.txt, where: {problem: vdpol}, key: process_ms}
        target: "ratio >= 2"
      - figure: "VDPOL: correct digits, blocksim bdf against SciPy LSODA"
        value: {file: stiff/blocksim.txt, where: {problem: vdpol}, key: scd}
        baseline: {file: stiff/scipy.txt, where: {problem: vdpol, method: LSODA}, key: scd}
        target: "ratio >= 1"
      - figure: "VDPOL: correct digits, blocksim bdf against SciPy BDF"
        value: {file: stiff/blocksim.txt, where: {problem: vdpol}, key: scd}
        baseline: {file: stiff/scipy.txt, where: {problem: vdpol, method: BDF}, key: scd}
        target: "ratio >= 1"
      - figure: "heat rod: blocksim bdf against plain CVODE"
        value: {file: stiff/blocksim.txt, where: {problem: heat_rod_50}}
        baseline: {file: stiff/cvode_plain.txt, where: {problem: heat_rod_50}}
        target: "ratio <= 1.2"
        note: moonshot 1.1
      - figure: "heat rod: fastest SciPy against blocksim bdf"
        value: {file: stiff/scipy.txt, where: {problem: heat_rod_50}}
        baseline: {file: stiff/blocksim.txt, where: {problem: heat_rod_50}}
        target: "ratio >= 5"
      - figure: "heat rod: SciPy BDF against blocksim bdf"
        value: {file: stiff/scipy.txt, where: {problem: heat_rod_50, method: BDF}}
        baseline: {file: stiff/blocksim.txt, where: {problem: heat_rod_50}}
        target: "ratio >= 50"
      # The issue's target for the whole process is on the other three problems.
      - figure: "heat rod: fastest SciPy against the whole blocksim run process"
        value: {file: stiff/scipy.txt, where: {problem: heat_rod_50}}
        baseline: {file: stiff/blocksim.txt, where: {problem: heat_rod_50}, key: process_ms}
      - figure: "heat rod: correct digits, blocksim bdf against SciPy LSODA"
        value: {file: stiff/blocksim.txt, where: {problem: heat_rod_50}, key: scd}
        baseline: {file: stiff/scipy.txt, where: {problem: heat_rod_50, method: LSODA}, key: scd}
        target: "ratio >= 1"
      - figure: "heat rod: correct digits, blocksim bdf against SciPy BDF"
        value: {file: stiff/blocksim.txt, where: {problem: heat_rod_50}, key: scd}
        baseline: {file: stiff/scipy.txt, where: {problem: heat_rod_50, method: BDF}, key: scd}
        target: "ratio >= 1"

  # bench/python_overhead.py (scripts/bench.sh runs it when the module is built): the Python binding against
  # the same work in C++, one entry per run, alternating where two things are compared; the load is in the
  # JSON. Overheads: the least over the calls of (whole Python call - its simulate()). run_many and the sweep
  # in CPU seconds (this VM is shared: its wall time says more about the others' builds than about either).
  # rne: CPU ns per state, a batch of 10^5 random states (14 MB of inputs) against the C++ bench's loop over a
  # ring of 64 (in cache); target ratio <= 1.25, i.e. at least 0.8x the C++ speed.
  - name: python
    title: Python binding (bench/python_overhead.py)
    value: Python
    baseline: C++
    defaults: {file: python_bench.json, best: min}
    digits: 2
    figures:
      - {figure: "mass_spring_damper, one run: binding overhead (us per call)",
         value: {benchmark: "mass_spring_damper run", key: overhead_us}, target: "<= 50", digits: 1}
      - {figure: "ismc_6dof, one run: binding overhead (% of the run)",
         value: {benchmark: "ismc_6dof run", key: overhead_pct}, target: "<= 5"}
      - {figure: "run_many against blocksim sweep, 1000 PUMA runs, 2 threads (CPU s)",
         value: {benchmark: "run_many, 1000 PUMA runs, 2 threads", key: cpu_s},
         baseline: {benchmark: "blocksim sweep, 1000 PUMA runs, 2 threads", key: cpu_s}, target: "ratio <= 1.1"}
      - {figure: "rne, 6 joints: batched over 10^5 states against the C++ per call (CPU ns per state)",
         value: {benchmark: "rne batched over 10^5 states, Python", key: cpu_ns},
         baseline: {benchmark: "rne per call, C++ (robot_dynamics_bench BM_rne/joints:6/generated:1)", key: cpu_ns},
         target: "ratio <= 1.25", digits: 1, note: "speed >= 0.8 x"}
      - {figure: "the same against the C++ loop over the same 10^5 states in the same layout",
         value: {benchmark: "rne batched over 10^5 states, Python", key: cpu_ns},
         baseline: {benchmark: "rne over 10^5 states, C++ loop (robot_dynamics_bench BM_rne_batch/states:100000)", key: cpu_ns},
         target: "ratio <= 1.25", digits: 1, note: "speed >= 0.8 x"}
      - {figure: "the same over 10^3 states (in the cache, as the C++ bench's 64 are)",
         value: {benchmark: "rne batched over 10^3 states, Python", key: cpu_ns},
         baseline: {benchmark: "rne per call, C++ (robot_dynamics_bench BM_rne/joints:6/generated:1)", key: cpu_ns},
         target: "ratio <= 1.25", digits: 1, note: "speed >= 0.8 x"}

  # bench/inspect_bench.py: `blocksim inspect` on the demo's paper study folder (out/paper; the quick study
  # without `make demo`) and on a scope of 10^7 rows: the best of 3 whole commands, the page's size, and
  # headless Chromium's time from navigation to the first panels drawn. The issue's targets: 2 s, 20 MB, 2 s.
  - name: inspect
    title: The inspector's page (bench/inspect_bench.py; whole blocksim inspect, Chromium draw)
    value: value
    defaults: {file: inspect_bench.json, best: min}
    digits: 2
    figures:
      - {figure: "paper study folder: write (s)", value: {benchmark: "study folder", key: write_s}, target: "<= 2"}
      - {figure: "paper study folder: size (MB)", value: {benchmark: "study folder", key: size_mb}, target: "<= 20"}
      - {figure: "paper study folder: drawn (s)", value: {benchmark: "study folder", key: draw_s}, target: "<= 2"}
      - {figure: "10^7-row scope: write (s)", value: {benchmark: "10^7-row scope", key: write_s}, target: "<= 2",
         note: "reading a 200 MB CSV"}
      - {figure: "10^7-row scope: size (MB)", value: {benchmark: "10^7-row scope", key: size_mb}, target: "<= 20"}
      - {figure: "10^7-row scope: drawn (s)", value: {benchmark: "10^7-row scope", key: draw_s}, target: "<= 2"}
