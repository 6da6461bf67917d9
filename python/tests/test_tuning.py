"""blocksim.tune and blocksim.sweep against `blocksim tune` and `blocksim sweep` with the same arguments."""
import os

import numpy as np
import pytest

import blocksim
from conftest import cli, read_csv

TUNE = "diagrams/puma560/pid_tune.yaml"
SWEEP = "diagrams/puma560/pid_robust_sweep.yaml"


def test_tune_equals_cli(tmp_path):
    r = blocksim.tune(TUNE, threads=2, out=tmp_path / "py", iterations=2, particles=4)
    cli("tune", TUNE, "--threads", 2, "--iterations", 2, "--particles", 4, "--out", tmp_path / "cli",
        "--no-plot", "-q")
    with open(tmp_path / "cli" / "best.yaml") as a, open(tmp_path / "py" / "best.yaml") as b:
        assert a.read() == b.read()
    assert list(r.best) == ["ctrl.kp[0]", "ctrl.kp[1]", "ctrl.kp[2]", "ctrl.ki[0]", "ctrl.ki[1]", "ctrl.ki[2]",
                            "ctrl.kd[0]", "ctrl.kd[1]", "ctrl.kd[2]"]
    ref = read_csv(tmp_path / "cli" / "convergence.csv")
    for col in ("iteration", "best", "mean", "worst", "evaluations", "failures"):
        np.testing.assert_array_equal(r.history[col], ref[col])
    assert r.objective == r.history["best"][-1]
    assert r.iterations == 2 and r.evaluations == 8  # 4 particles x 2 iterations
    assert 0 <= r.failures < r.evaluations
    assert os.path.isfile(os.path.join(r.out_dir, "best.yaml"))


def test_sweep_equals_cli(tmp_path):
    r = blocksim.sweep(SWEEP, threads=2, out=tmp_path / "py", set={"ctrl.kp": [300, 300, 300]})
    cli("sweep", SWEEP, "--threads", 2, "--out", tmp_path / "cli", "--set", "ctrl.kp=[300.0, 300.0, 300.0]")
    with open(tmp_path / "cli" / "sweep.csv") as a, open(r.csv) as b:
        assert a.read() == b.read()
    assert r.runs == 6 and r.failed == 0
    np.testing.assert_array_equal(r.table["payload"], [0, 1, 2, 3, 4, 5])
    assert np.all(np.isfinite(r.table["mse"]))


def test_bad_tuning_input(tmp_path):
    with pytest.raises(blocksim.InputError, match="no_such"):
        blocksim.tune("diagrams/puma560/no_such_tune.yaml", out=tmp_path)
    with pytest.raises(TypeError, match="iterations"):
        blocksim.tune(TUNE, iterations="2", out=tmp_path)
    with pytest.raises(TypeError, match="threads"):
        blocksim.sweep(SWEEP, threads=-2, out=tmp_path)


# A mass under PD control (tests/tuning/study_test.cpp's study): tuned, run, swept and measured in seconds.
PD = """name: pd_mass
solver: {method: rk4, t_end: 4.0, dt: 0.005, log_dt: 0.01}
parameters: {kp: 4.0, kd: 1.0, m: 1.0}
blocks:
  - {name: ref, type: step, params: {time: 0.0, initial: 0.0, final: 1.0}}
  - {name: err, type: sum, params: {signs: "+-"}}
  - {name: p, type: gain, params: {k: $kp}}
  - {name: d, type: gain, params: {k: $kd}}
  - {name: u, type: sum, params: {signs: "+-"}}
  - {name: acc, type: gain, params: {k: "1/$m"}}
  - {name: vel, type: integrator, params: {x0: 0.0}}
  - {name: pos, type: integrator, params: {x0: 0.0}}
  - {name: resp, type: scope, params: {file: resp.csv, labels: [x1, x1_ref]}}
  - {name: force, type: scope, params: {file: force.csv, labels: [f1]}}
connections:
  - ref -> err.u1
  - pos -> err.u2
  - err -> p
  - p -> u.u1
  - vel -> d
  - d -> u.u2
  - u -> acc
  - acc -> vel
  - vel -> pos
  - pos -> resp.u1
  - ref -> resp.u2
  - u -> force
"""
PD_TUNE = """diagram: pd.yaml
tunables:
  - {name: kp, lower: 1, upper: 25}
  - {name: kd, lower: 0.5, upper: 20, scale: log}
objective:
  terms: [{metric: mse, scope: resp, columns: [x1], ref: [x1_ref]}]
pso: {particles: 6, iterations: 5, seed: 2}
"""
PD_SWEEP = """diagram: pd.yaml
objective:
  terms:
    - {name: mse, metric: mse, scope: resp, columns: [x1], ref: [x1_ref]}
    - {name: peak_force, metric: peak, scope: force, columns: [f1], weight: 0}
sweep: {grid: {m: [1, 2]}}
"""
PD_STUDY = """study: pd
links: 1
controllers:
  - {name: PD, id: pd, tune: tune.yaml, diagram: pd.yaml, sweep: sweep.yaml}
signals:
  position: {file: resp.csv, column: "x{i}", reference: "x{i}_ref"}
  torque: {file: force.csv, column: "f{i}"}
"""


def test_study_equals_cli(tmp_path):
    for name, text in (("pd.yaml", PD), ("tune.yaml", PD_TUNE), ("sweep.yaml", PD_SWEEP), ("s.yaml", PD_STUDY)):
        (tmp_path / name).write_text(text)
    s = blocksim.study(tmp_path / "s.yaml", out=tmp_path / "py", quick=True, threads=1)
    cli("study", tmp_path / "s.yaml", "--out", tmp_path / "cli", "--quick", "--threads", 1, "-q")
    for f in ("metrics.csv", "tune/pd/best.yaml", "robust/pd/sweep.csv"):
        with open(tmp_path / "cli" / f) as a, open(tmp_path / "py" / f) as b:
            assert a.read() == b.read(), f
    assert s["out_dir"] == str(tmp_path / "py") and os.path.isfile(s["report"])
    assert list(s["metrics"]["controller"]) == ["PD"] and s["metrics"]["link"][0] == 1
    assert np.isfinite(s["metrics"]["mse"][0])
    with pytest.raises(blocksim.InputError, match="no controller or yardstick 'pdd'"):
        blocksim.study(tmp_path / "s.yaml", out=tmp_path / "x", quick=True, only=["pdd"])
