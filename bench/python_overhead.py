"""The Python binding's overhead (issue 26's speed targets), not part of make test:

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [--repeat N]

For one run of diagrams/examples/mass_spring_damper.yaml and of diagrams/puma560/ismc_6dof.yaml: the time
of the whole Python call d.run() against the library's own simulate() of the same call (Result.wall_time,
measured in C++ around simulate, set-up excluded) and against `blocksim run --stats` (solve_seconds, the
same simulate() in the command line's process). Then run_many of a grid of PUMA runs against `blocksim sweep`
semantics (sequential runs), and batched rne over 10^5 states per state. Minimum over the repeats.
"""
import argparse
import os
import subprocess
import time

import numpy as np

import blocksim

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BINARY = os.path.join(ROOT, "build", "bin", "blocksim")


def cli_solve_seconds(path, repeat):
    best = float("inf")
    for _ in range(repeat):
        out = subprocess.run([BINARY, "run", path, "--stats", "-q", "--out", "/tmp/blocksim-bench"],
                             capture_output=True, text=True, check=True).stdout
        stats = dict(line.split(" ", 1) for line in out.splitlines())
        best = min(best, float(stats["solve_seconds"]))
    return best


def one_run(path, repeat):
    d = blocksim.load(os.path.join(ROOT, path))
    d.run()  # warm: page in, first allocations
    call, sim = float("inf"), float("inf")
    overhead = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        r = d.run()
        t1 = time.perf_counter()
        call, sim = min(call, t1 - t0), min(sim, r.wall_time)
        overhead = min(overhead, (t1 - t0) - r.wall_time)
    cli = cli_solve_seconds(os.path.join(ROOT, path), max(3, repeat // 10))
    print("| %s | %.1f µs | %.1f µs | %.1f µs | %.1f µs (%.2f %%) | %+.2f %% |" % (
        os.path.basename(path), cli * 1e6, sim * 1e6, call * 1e6, overhead * 1e6, 100 * overhead / sim,
        100 * (call - cli) / cli))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=20)
    a = ap.parse_args()
    print("| diagram | CLI simulate | Python: simulate | Python: whole call | binding overhead | call vs CLI |")
    print("|---|---:|---:|---:|---:|---:|")
    one_run("diagrams/examples/mass_spring_damper.yaml", a.repeat * 10)
    one_run("diagrams/puma560/ismc_6dof.yaml", max(3, a.repeat // 4))

    d = blocksim.load(os.path.join(ROOT, "diagrams/puma560/pid.yaml"))
    grid = [{"ctrl.kp[0]": kp} for kp in np.linspace(100, 1000, 40)]
    t0 = time.perf_counter()
    d.run_many(grid, threads=2, t_end=2)
    many = time.perf_counter() - t0
    t0 = time.perf_counter()
    for s in grid:
        d.run(set=s, t_end=2)
    seq = time.perf_counter() - t0
    print("\nrun_many of %d PUMA runs (pid.yaml, 2 s): 2 threads %.3f s, one after the other with run() %.3f s"
          % (len(grid), many, seq))

    arm = blocksim.robot("puma560")
    rng = np.random.default_rng(0)
    q, qd, qdd = (rng.uniform(-1, 1, (100000, 6)) for _ in range(3))
    best, cpu = float("inf"), float("inf")
    for _ in range(5):
        t0, c0 = time.perf_counter(), time.process_time()
        arm.rne(q, qd, qdd)
        best, cpu = min(best, time.perf_counter() - t0), min(cpu, time.process_time() - c0)
    one = float("inf")
    for _ in range(5):
        t0 = time.perf_counter()
        for i in range(1000):
            arm.rne(q[i], qd[i], qdd[i])
        one = min(one, (time.perf_counter() - t0) / 1000)
    print("rne over 10^5 states in one batched call: %.1f ns per state (%.1f ns of CPU time); one call per "
          "state: %.2f µs" % (best / 1e5 * 1e9, cpu / 1e5 * 1e9, one * 1e6))
    print("(the Robotics Toolbox for Python is not packaged by Debian, so it is not beside these figures)")


if __name__ == "__main__":
    main()
