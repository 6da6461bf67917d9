"""Monte-Carlo robustness of the real arm's tuned ISMC: random payloads and drive frictions it does not know.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/montecarlo_ismc.py [--runs N] [--out OUT.png]

Takes the ISMC-PSO gains of the shipped real-arm study (docs/results/real_arm/report.md, "### ISMC-PSO"),
draws N arms (payload uniform in [0, 5] kg, friction scale uniform in [0.7, 1.3], seed 1), runs
diagrams/puma560/real_arm/ismc.yaml on each with run_many (all cores, the GIL released) and draws the
histograms of the MSE and of the final error (mean over joints 1-3) into OUT.png (default
docs/img/python_montecarlo.png).
"""
import argparse
import os

import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import blocksim

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def tuned_gains(report, section="### ISMC-PSO"):
    """{target: value} of a tuned-parameter table of a study report (| `name` | value | lower | ...)."""
    with open(report, encoding="utf-8") as f:
        lines = f.read().split(section, 1)[1].splitlines()[1:]
    gains = {}
    for line in lines:
        if line.startswith("#"):
            break
        if line.startswith("| `"):
            cells = [c.strip() for c in line.strip("|").split("|")]
            gains[cells[0].strip("`")] = float(cells[1])
    return gains


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--out", default=os.path.join(ROOT, "docs/img/python_montecarlo.png"))
    a = ap.parse_args()

    gains = tuned_gains(os.path.join(ROOT, "docs/results/real_arm/report.md"))
    d = blocksim.load(os.path.join(ROOT, "diagrams/puma560/real_arm/ismc.yaml"))
    rng = np.random.default_rng(1)
    payload = rng.uniform(0, 5, a.runs)
    friction = rng.uniform(0.7, 1.3, a.runs)
    settings = [dict(gains, payload=p, friction_scale=f) for p, f in zip(payload, friction)]
    results = d.run_many(settings)

    mse, final = np.empty(a.runs), np.empty(a.runs)
    for i, r in enumerate(results):
        s = r.scopes["joints"]
        e = np.stack([s["q%d" % j] - s["q%d_ref" % j] for j in (1, 2, 3)])
        mse[i] = np.mean(e**2)                 # over the samples and the three joints
        final[i] = np.mean(np.abs(e[:, -1]))   # at t = 10 s
    print("%d runs: MSE %.5f .. %.5f (median %.5f); final error %.2e .. %.2e rad (median %.2e)"
          % (a.runs, mse.min(), mse.max(), np.median(mse), final.min(), final.max(), np.median(final)))
    worst = int(np.argmax(final))
    print("largest final error with payload %.2f kg, friction x %.2f" % (payload[worst], friction[worst]))

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.4), dpi=110)
    ax1.hist(mse, bins=30, color="tab:blue")
    ax1.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(5))
    ax1.set_xlabel("MSE over joints 1-3 [rad²]")
    ax1.set_ylabel("runs")
    ax2.hist(final, bins=np.geomspace(max(final.min(), 1e-12), final.max() * 1.01, 30), color="tab:orange")
    ax2.set_xscale("log")
    ax2.set_xlabel("final error, mean over joints 1-3 [rad]")
    fig.suptitle("Tuned ISMC on the real arm: %d random payloads (0-5 kg) and frictions (±30 %%)" % a.runs)
    fig.tight_layout()
    fig.savefig(a.out)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
