"""The Python binding's speed (issue 26's targets), run by `make bench` (scripts/bench.sh):

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [--build build] [--repeat N]
        [--json out/bench/python_bench.json]

1. One run of diagrams/examples/mass_spring_damper.yaml and of diagrams/puma560/ismc_6dof.yaml: the whole
   Python call d.run() against what the library does in C++ inside it, building the Context
   (Result.setup_time) and simulate() (Result.wall_time), both timed in C++; the least over the repeats of
   the difference is the binding's overhead (targets: <= 50 us a call on the small diagram, <= 5 % of the
   C++ part on the ISMC). Beside it, `blocksim run --stats`'s solve_seconds, the same simulate() in the
   command line's process.
2. d.run_many of the 1000 PUMA runs of bench/python_sweep.yaml (pid.yaml, 1 s each) on 2 threads against
   `blocksim sweep bench/python_sweep.yaml --threads 2`, the same grid (target: within 1.1x), alternating,
   each timed in CPU seconds (this process's, or the child's) and in wall seconds.
3. Batched arm.rne over 10^5 random states against the C++ per-state figure, BM_rne/joints:6/generated:1 of
   build/bin/robot_dynamics_bench, alternating (target: >= 0.8x its speed), in CPU ns per state; beside it
   a batch of 10^3 of them (in the cache, as the C++ bench's ring of 64 states is), and the C++ loop over
   10^5 states held as NumPy holds them (BM_rne_batch/states:100000: the same memory traffic as the batch).

The machine may be shared: every figure is the best (least) of alternating runs, CPU time where threads
or other processes could make wall time lie, and the JSON (Google Benchmark's shape, one entry per run;
bench_report's section "python" of bench/targets.yaml) records the load. The Robotics Toolbox for Python
is not packaged by Debian (no python3-roboticstoolbox), so it is not beside the rne figure.
"""
import argparse
import json
import os
import resource
import subprocess
import tempfile
import time

import numpy as np

import blocksim

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SWEEP = os.path.join(ROOT, "bench", "python_sweep.yaml")
RNE_BENCH = "BM_rne/joints:6/generated:1"
RNE_LOOP = "BM_rne_batch/states:100000"


def load():
    return " ".join(open("/proc/loadavg").read().split()[:3])


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


class Record:
    """The entries of the JSON file: one per run, {name, repetition_index, KEY: number...}."""

    def __init__(self):
        self.entries = []
        self.start_load = load()

    def add(self, name, index, **values):
        self.entries.append(dict(name=name, run_type="iteration", repetition_index=index, **values))

    def write(self, path):
        doc = {"context": {"host_name": os.uname().nodename, "num_cpus": os.cpu_count(),
                           "load": "%s (start), %s (end)" % (self.start_load, load()),
                           "rtb": "the Robotics Toolbox for Python is not packaged by Debian"},
               "benchmarks": self.entries}
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            json.dump(doc, f, indent=1)


def cli_solve_seconds(binary, path, repeat):
    best = float("inf")
    with tempfile.TemporaryDirectory() as out:
        for _ in range(repeat):
            text = subprocess.run([binary, "run", path, "--stats", "-q", "--out", out], capture_output=True,
                                  text=True, check=True).stdout
            stats = dict(line.split(" ", 1) for line in text.splitlines())
            best = min(best, float(stats["solve_seconds"]))
    return best


def one_run(rec, binary, path, repeat, label):
    d = blocksim.load(os.path.join(ROOT, path))
    d.run()  # warm: page in, first allocations
    call = sim = setup = overhead = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        r = d.run()
        t1 = time.perf_counter()
        call, sim, setup = min(call, t1 - t0), min(sim, r.wall_time), min(setup, r.setup_time)
        overhead = min(overhead, (t1 - t0) - r.setup_time - r.wall_time)
    cli = cli_solve_seconds(binary, os.path.join(ROOT, path), max(3, repeat // 10))
    rec.add(label, 0, overhead_us=overhead * 1e6, overhead_pct=100 * overhead / (setup + sim),
            call_us=call * 1e6, setup_us=setup * 1e6, simulate_us=sim * 1e6, cli_simulate_us=cli * 1e6,
            calls=repeat, load=load())
    print("| %s | %.1f µs | %.1f µs | %.1f µs | %.1f µs | %.1f µs (%.2f %%) | load %s |" % (
        os.path.basename(path), cli * 1e6, setup * 1e6, sim * 1e6, call * 1e6, overhead * 1e6,
        100 * overhead / (setup + sim), load()))


def run_many_against_sweep(rec, binary, repeat):
    spec = open(SWEEP).read()
    assert "t_end: 1.0" in spec
    d = blocksim.load(os.path.join(ROOT, "diagrams/puma560/pid.yaml"))
    # The grid of the spec, in its order (first axis slowest), as run_many settings.
    kp = [100 + 20 * i for i in range(40)]
    kd = [10 + 2 * i for i in range(25)]
    grid = [{"ctrl.kp[0]": p, "ctrl.kd[0]": v} for p in kp for v in kd]
    d.run_many(grid[:10], threads=2, t_end=1.0)  # warm
    with tempfile.TemporaryDirectory() as out:
        for i in range(repeat):
            c0, t0 = children_cpu(), time.perf_counter()
            subprocess.run([binary, "sweep", SWEEP, "--threads", "2", "--out", out], capture_output=True,
                           check=True)
            cli_cpu, cli_wall = children_cpu() - c0, time.perf_counter() - t0
            rec.add("blocksim sweep, 1000 PUMA runs, 2 threads", i, cpu_s=cli_cpu, wall_s=cli_wall, load=load())
            c0, t0 = time.process_time(), time.perf_counter()
            rs = d.run_many(grid, threads=2, t_end=1.0)
            py_cpu, py_wall = time.process_time() - c0, time.perf_counter() - t0
            assert len(rs) == 1000 and all(r.ok for r in rs)
            del rs
            rec.add("run_many, 1000 PUMA runs, 2 threads", i, cpu_s=py_cpu, wall_s=py_wall, load=load())
            print("run_many %.3f s CPU %.3f s wall | blocksim sweep %.3f s CPU %.3f s wall | load %s"
                  % (py_cpu, py_wall, cli_cpu, cli_wall, load()))


def rne_against_cpp(rec, build, repeat):
    arm = blocksim.robot("puma560")
    rng = np.random.default_rng(0)
    q, qd, qdd = (rng.uniform(-1, 1, (100000, 6)) for _ in range(3))
    arm.rne(q, qd, qdd)  # warm
    prog = os.path.join(build, "bin", "robot_dynamics_bench")
    for i in range(repeat):
        if os.access(prog, os.X_OK):
            text = subprocess.run([prog, "--benchmark_filter=^(%s|%s)$" % (RNE_BENCH, RNE_LOOP),
                                   "--benchmark_format=json", "--benchmark_min_time=0.3"],
                                  capture_output=True, text=True, check=True).stdout
            runs = {e["name"]: e for e in json.loads(text)["benchmarks"]}
            b = runs[RNE_BENCH]
            scale = {"ns": 1.0, "us": 1e3, "ms": 1e6}[b["time_unit"]]
            rec.add("rne per call, C++ (robot_dynamics_bench %s)" % RNE_BENCH, i, cpu_ns=b["cpu_time"] * scale,
                    load=load())
            loop_ns = runs[RNE_LOOP]["per_state"] * 1e9  # seconds per state (of CPU time)
            rec.add("rne over 10^5 states, C++ loop (robot_dynamics_bench %s)" % RNE_LOOP, i, cpu_ns=loop_ns,
                    load=load())
            cpp = "%.1f ns, C++ loop over the same 10^5 states %.1f ns" % (b["cpu_time"] * scale, loop_ns)
        else:
            cpp = "not run (%s not built: make bench builds it)" % prog
        c0, t0 = time.process_time(), time.perf_counter()
        arm.rne(q, qd, qdd)
        cpu, wall = time.process_time() - c0, time.perf_counter() - t0
        rec.add("rne batched over 10^5 states, Python", i, cpu_ns=cpu / 1e5 * 1e9, wall_ns=wall / 1e5 * 1e9,
                load=load())
        # The first 10^3 of them (0.2 MB: in the cache), 100 times: what the batch costs without memory.
        c0 = time.process_time()
        for _ in range(100):
            arm.rne(q[:1000], qd[:1000], qdd[:1000])
        small = (time.process_time() - c0) / 1e5 * 1e9
        rec.add("rne batched over 10^3 states, Python", i, cpu_ns=small, load=load())
        print("rne: Python batched %.1f ns CPU (%.1f ns wall) per state, over 10^3 states %.1f ns CPU | C++ per "
              "call %s | load %s" % (cpu / 1e5 * 1e9, wall / 1e5 * 1e9, small, cpp, load()))
    print("(the Robotics Toolbox for Python is not packaged by Debian, so it is not beside these figures)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--repeat", type=int, default=20)
    ap.add_argument("--json", default=None, help="write the runs here (Google Benchmark's JSON shape)")
    a = ap.parse_args()
    binary = os.path.join(a.build, "bin", "blocksim")
    rec = Record()
    print("| diagram | CLI simulate | Python: Context | Python: simulate | Python: whole call | binding overhead | |")
    print("|---|---:|---:|---:|---:|---:|---|")
    one_run(rec, binary, "diagrams/examples/mass_spring_damper.yaml", a.repeat * 10, "mass_spring_damper run")
    one_run(rec, binary, "diagrams/puma560/ismc_6dof.yaml", max(3, a.repeat // 4), "ismc_6dof run")
    run_many_against_sweep(rec, binary, max(3, a.repeat // 5))
    rne_against_cpp(rec, a.build, max(3, a.repeat // 4))
    if a.json:
        rec.write(a.json)
        print("wrote", a.json)


if __name__ == "__main__":
    main()
