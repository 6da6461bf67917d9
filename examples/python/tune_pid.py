"""The paper's PID tuning from Python: PSO over the nine gains of diagrams/puma560/pid_tune.yaml.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/tune_pid.py [--iterations N] [--particles N]
                                                                       [--out DIR]

blocksim.tune runs what `blocksim tune` runs (the spec's 20 particles x 100 iterations unless told
otherwise; about half a minute on two cores), then this script prints the best gains, runs the tuned
diagram and plots the convergence and the step responses into DIR/tune_pid.png (default out/tune/pid_tune/).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import blocksim

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--iterations", type=int)
    ap.add_argument("--particles", type=int)
    ap.add_argument("--out", default=os.path.join(ROOT, "out/tune/pid_tune"))
    a = ap.parse_args()

    res = blocksim.tune(os.path.join(ROOT, "diagrams/puma560/pid_tune.yaml"), out=a.out,
                        iterations=a.iterations, particles=a.particles)
    print("best objective (MSE) %.6g after %d evaluations" % (res.objective, res.evaluations))
    for name, value in res.best.items():
        print("  %-11s %.6g" % (name, value))

    run = blocksim.load(os.path.join(ROOT, "diagrams/puma560/pid.yaml")).run(set=res.best)
    s = run.scopes["joints"]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.4), dpi=110)
    ax1.semilogy(res.history["iteration"], res.history["best"], label="best")
    ax1.semilogy(res.history["iteration"], res.history["mean"], label="mean of the swarm")
    ax1.set_xlabel("iteration")
    ax1.set_ylabel("objective")
    ax1.legend()
    for j in (1, 2, 3):
        ax2.plot(s["t"], s["q%d" % j], label="q%d" % j)
    ax2.plot(s["t"], s["q1_ref"], "k--", lw=0.8, label="reference")
    ax2.set_xlabel("t [s]")
    ax2.set_ylabel("joint angle [rad]")
    ax2.legend()
    fig.tight_layout()
    path = os.path.join(a.out, "tune_pid.png")
    fig.savefig(path)
    print("wrote", path)


if __name__ == "__main__":
    main()
