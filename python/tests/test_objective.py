"""blocksim.tune with a Python objective against the same objective built in, and progress callbacks."""
import math
import os

import numpy as np
import pytest

import blocksim
from test_tuning import PD, PD_SWEEP

# test_tuning's PD spec, run to the end (no early stopping, which would leave runs out of the iteration's
# mean and worst), so that every column of the history can be compared.
PD_TUNE = """diagram: pd.yaml
tunables:
  - {name: kp, lower: 1, upper: 25}
  - {name: kd, lower: 0.5, upper: 20, scale: log}
objective:
  terms: [{metric: mse, scope: resp, columns: [x1], ref: [x1_ref]}]
pso: {particles: 6, iterations: 5, seed: 2}
run: {early_stop: false}
"""
PARAMS = {"kp": (1, 25), "kd": (0.5, 20, "log")}


@pytest.fixture
def pd(tmp_path):
    for name, text in (("pd.yaml", PD), ("tune.yaml", PD_TUNE), ("sweep.yaml", PD_SWEEP)):
        (tmp_path / name).write_text(text)
    return tmp_path


def mse_in_order(scopes):
    """The built-in mse (analysis/step_metrics.cpp): the squared errors summed in row order, over the rows."""
    s = 0.0
    resp = scopes["resp"]
    for y, r in zip(resp["x1"].tolist(), resp["x1_ref"].tolist()):
        s += (r - y) * (r - y)
    return s / len(resp["t"])


def test_python_objective_equals_builtin(pd):
    ref = blocksim.tune(pd / "tune.yaml", threads=2, out=pd / "builtin")
    calls = []

    def objective(scopes):
        calls.append(1)
        return mse_in_order(scopes)

    r = blocksim.tune(blocksim.load(pd / "pd.yaml"), params=PARAMS, objective=objective, particles=6,
                      iterations=5, seed=2, threads=2, out=pd / "py")
    assert r.best == ref.best  # the same point, to the bit
    assert r.objective == ref.objective
    for col in ("iteration", "best", "mean", "worst", "evaluations", "failures"):
        np.testing.assert_array_equal(r.history[col], ref.history[col])
    assert len(calls) == 30 == r.evaluations and r.failures == 0 and not r.interrupted
    with open(pd / "builtin" / "convergence.csv") as a, open(pd / "py" / "convergence.csv") as b:
        assert [line.split(",")[:6] for line in a] == [line.split(",")[:6] for line in b]
    # A diagram file works as well as a Diagram; NumPy's mean sums in another order (pairwise), so only
    # to rounding.
    n = blocksim.tune(pd / "pd.yaml", params=PARAMS, particles=6, iterations=5, seed=2, threads=1,
                      objective=lambda s: np.mean((s["resp"]["x1_ref"] - s["resp"]["x1"]) ** 2))
    assert n.out_dir is None
    np.testing.assert_allclose(list(n.best.values()), list(ref.best.values()), rtol=1e-9)
    np.testing.assert_allclose(n.objective, ref.objective, rtol=1e-9)


def test_objective_sees_the_runs_scopes(pd):
    d = blocksim.load(pd / "pd.yaml")
    seen = []

    def objective(scopes):
        seen.append({k: dict(v) for k, v in scopes.items()})
        return float(scopes["force"]["f1"][-1])

    # One particle, one iteration: the best point is the one point run.
    r = blocksim.tune(d, params={"kp": (2, 3)}, objective=objective, particles=1, iterations=1, seed=5)
    assert len(seen) == 1 and 2 <= r.best["kp"] <= 3
    again = d.run(set={"kp": r.best["kp"]})
    assert set(seen[0]) == set(again.scopes) == {"resp", "force"}
    for scope in ("resp", "force"):
        assert set(seen[0][scope]) == set(again.scopes[scope])
        for label, column in seen[0][scope].items():
            np.testing.assert_array_equal(column, again.scopes[scope][label])
    assert r.objective == again.scopes["force"]["f1"][-1]


def test_objective_that_raises(pd):
    d = blocksim.load(pd / "pd.yaml")

    def boom(scopes):
        raise ZeroDivisionError("boom")

    with pytest.raises(ZeroDivisionError, match="boom") as info:
        blocksim.tune(d, params=PARAMS, objective=boom, particles=4, iterations=3)
    assert any("raised by the objective at {'kp':" in n for n in info.value.__notes__)
    # The interpreter and the diagram live on.
    assert d.run().ok
    r = blocksim.tune(d, params=PARAMS, objective=mse_in_order, particles=2, iterations=2)
    assert r.iterations == 2 and math.isfinite(r.objective)


@pytest.mark.parametrize("value, error, match", [
    (float("nan"), ValueError, "returned nan"),
    (float("inf"), ValueError, "returned inf"),
    ("0.5", TypeError, "real number, got str '0.5'"),
    (None, TypeError, "real number, got NoneType"),
    (np.array([1.0, 2.0]), TypeError, "real number, got ndarray"),
    (True, TypeError, "real number, got bool"),
])
def test_objective_returning_a_non_number(pd, value, error, match):
    with pytest.raises(error, match=match):
        blocksim.tune(pd / "pd.yaml", params=PARAMS, objective=lambda s: value, particles=2, iterations=2)


def test_objective_returning_numpy_scalars(pd):
    for value in (np.float32(0.25), np.int64(3), np.array(0.5)):
        r = blocksim.tune(pd / "pd.yaml", params=PARAMS, objective=lambda s: value, particles=2, iterations=1)
        assert r.objective == float(value)


def test_bad_objective_arguments(pd):
    d = blocksim.load(pd / "pd.yaml")
    with pytest.raises(blocksim.InputError, match="did you mean 'kp'"):
        blocksim.tune(d, params={"kpp": (1, 2)}, objective=mse_in_order)
    with pytest.raises(TypeError, match=r"params\['kp'\] must be \(lower, upper\)"):
        blocksim.tune(d, params={"kp": 3}, objective=mse_in_order)
    with pytest.raises(TypeError, match="a bound is a number"):
        blocksim.tune(d, params={"kp": ("1", 2)}, objective=mse_in_order)
    with pytest.raises(ValueError, match="lower"):
        blocksim.tune(d, params={"kp": (2, 1)}, objective=mse_in_order)
    with pytest.raises(ValueError, match="lower"):
        blocksim.tune(d, params={"kp": (0, 1, "log")}, objective=mse_in_order)
    with pytest.raises(TypeError, match="non-empty dict"):
        blocksim.tune(d, params={}, objective=mse_in_order)
    with pytest.raises(TypeError, match="objective must be callable"):
        blocksim.tune(d, params=PARAMS, objective="mse")
    with pytest.raises(TypeError, match="params= goes with objective="):
        blocksim.tune(pd / "tune.yaml", params=PARAMS)
    with pytest.raises(TypeError, match="progress must be callable"):
        blocksim.tune(d, params=PARAMS, objective=mse_in_order, progress=3)


def test_failed_runs_cost_the_penalty_without_calling_fn(pd):
    # m = 0 makes the acceleration gain 1/0: every run fails, fn is never called, each costs the penalty.
    calls = []
    r = blocksim.tune(pd / "pd.yaml", params={"m": (0.0, 0.0 + 1e-300)}, objective=lambda s: calls.append(1),
                      particles=2, iterations=2, penalty=123.0)
    assert calls == [] and r.failures == r.evaluations == 4 and r.objective == 123.0


@pytest.mark.parametrize("form", ["spec", "python"])
def test_progress(pd, form):
    seen = []

    def progress(iteration, best, info):
        seen.append((iteration, best, info))

    if form == "spec":
        r = blocksim.tune(pd / "tune.yaml", out=pd / "o", progress=progress)
    else:
        r = blocksim.tune(pd / "pd.yaml", params=PARAMS, objective=mse_in_order, particles=6, iterations=5,
                          seed=2, progress=progress)
    assert [s[0] for s in seen] == [1, 2, 3, 4, 5]
    assert [s[1] for s in seen] == list(r.history["best"])
    last = seen[-1][2]
    assert last["iterations"] == 5 and last["evaluations"] == 30 and last["failures"] == 0
    assert last["best_position"] == r.best
    assert [s[2]["mean"] for s in seen] == list(r.history["mean"])
    assert set(last) == {"iterations", "best_position", "swarm_best", "mean", "worst", "evaluations",
                         "failures", "seconds"}


@pytest.mark.parametrize("form", ["spec", "python"])
def test_progress_stops_the_tuning(pd, form):
    def stop_at_2(iteration, best, info):
        return iteration < 2

    def raise_at_3(iteration, best, info):
        if iteration == 3:
            raise KeyError("enough")

    if form == "spec":
        run = lambda p: blocksim.tune(pd / "tune.yaml", out=pd / "o", progress=p)  # noqa: E731
    else:
        run = lambda p: blocksim.tune(pd / "pd.yaml", params=PARAMS, objective=mse_in_order,  # noqa: E731
                                      particles=6, iterations=5, seed=2, out=pd / "o", progress=p)
    r = run(stop_at_2)
    assert r.interrupted and r.iterations == 2 and len(r.history["best"]) == 2
    with pytest.raises(KeyError, match="enough"):
        run(raise_at_3)
    # Stopped cleanly: the files of iteration 3 are written (a spec's checkpoint too, resumable).
    with open(pd / "o" / "convergence.csv") as f:
        assert len(f.readlines()) == 1 + 3
    assert os.path.isfile(pd / "o" / "best.yaml")
    if form == "spec":
        assert os.path.isfile(pd / "o" / "checkpoint.txt")


def test_sweep_progress(pd):
    seen = []
    s = blocksim.sweep(pd / "sweep.yaml", threads=1, progress=lambda done, best, info: seen.append((done, best, info)))
    assert seen[-1][0] == s.runs == 2 and seen[-1][2] == {"runs": 2, "failed": 0}
    assert seen[-1][1] == np.min(s.table["total"])
    assert all(a[0] < b[0] for a, b in zip(seen, seen[1:]))

    def boom(done, best, info):
        raise RuntimeError("stop the sweep")

    # Six runs on one thread go in chunks of four: the exception after the first stops the sweep there.
    (pd / "six.yaml").write_text(PD_SWEEP.replace("m: [1, 2]", "m: [1, 2, 3, 4, 5, 6]"))
    with pytest.raises(RuntimeError, match="stop the sweep"):
        blocksim.sweep(pd / "six.yaml", threads=1, out=pd / "s2", progress=boom)
    assert not os.path.exists(pd / "s2" / "sweep.csv")
