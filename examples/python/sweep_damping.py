"""Sweep the damping of the mass-spring-damper and plot the step responses (the README's "From Python").

    PYTHONPATH=build/python /usr/bin/python3 examples/python/sweep_damping.py [OUT.png]

Runs diagrams/examples/mass_spring_damper.yaml once per damping value c on all cores (run_many, the GIL
released), prints each run's overshoot and draws x(t) of every run into OUT.png (default
docs/img/python_sweep.png).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt
import numpy as np

import blocksim

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def main(out):
    d = blocksim.load(os.path.join(ROOT, "diagrams/examples/mass_spring_damper.yaml"))
    dampings = [0.2, 0.5, 1.0, 2.0, 4.0]
    results = d.run_many([{"c": c} for c in dampings], t_end=15)
    fig, ax = plt.subplots(figsize=(7, 3.6), dpi=110)
    for c, r in zip(dampings, results):
        s = r.scopes["position"]
        final = 1.0 / d.parameters["k"]  # the static deflection F/k of the unit step
        overshoot = 100 * (s["x"].max() - final) / final
        print("c = %-4g overshoot %6.2f %%  steps %d" % (c, overshoot, r.stats["steps"]))
        ax.plot(s["t"], s["x"], label="c = %g N s/m" % c)
    ax.axhline(final, color="grey", lw=0.8, ls="--")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("position x [m]")
    ax.set_title("mass_spring_damper: unit step at t = 1 s, m = 1 kg, k = 2 N/m")
    ax.legend(loc="lower right", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out)
    print("wrote", out)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "docs/img/python_sweep.png"))
