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
