"""Diagrams from Python against `blocksim run`: the same arrays to the bit, the same CSV bytes."""
import gc
import os

import numpy as np
import pytest

import blocksim
from conftest import cli, read_csv

MSD = "diagrams/examples/mass_spring_damper.yaml"


def test_load_blocks_parameters_validate():
    d = blocksim.load(MSD)
    assert d.name == "mass_spring_damper"
    names = [b["name"] for b in d.blocks]
    assert names[:3] == ["force", "net", "accel"] and "scope" in names
    types = {b["name"]: b["type"] for b in d.blocks}
    assert types["vel"] == "integrator" and types["net"] == "sum"
    assert d.parameters == {"m": 1.0, "c": 0.5, "k": 2.0}
    assert d.validate() == []
    assert d.solver["method"] == "dopri5" and d.solver["t_end"] == 10.0


def test_run_equals_cli_csv_to_the_bit(tmp_path):
    d = blocksim.load(MSD)
    r = d.run(set={"k": 4, "m": 2.5}, t_end=20, solver="rk4", dt=1e-3)
    cli("run", MSD, "--set", "k=4", "--set", "m=2.5", "--t-end", 20, "--solver", "rk4", "--dt", "1e-3",
        "--out", tmp_path / "cli", "-q")
    ref = read_csv(tmp_path / "cli" / "position.csv")
    got = r.scopes["position"]
    assert list(got) == list(ref) == ["t", "x", "v"]
    for k in ref:
        assert got[k].dtype == np.float64
        np.testing.assert_array_equal(got[k], ref[k])
    assert got["t"][-1] == 20.0
    assert r.final["position"] == {"x": ref["x"][-1], "v": ref["v"][-1]}
    # to_csv writes what `blocksim run` writes, byte for byte.
    paths = r.to_csv(tmp_path / "py")
    assert [os.path.basename(p) for p in paths] == ["position.csv"]
    with open(tmp_path / "py" / "position.csv", "rb") as a, open(tmp_path / "cli" / "position.csv", "rb") as b:
        assert a.read() == b.read()


def test_default_run_equals_cli_dopri5(tmp_path):
    r = blocksim.load(MSD).run()
    cli("run", MSD, "--out", tmp_path, "-q")
    ref = read_csv(tmp_path / "position.csv")
    for k in ref:
        np.testing.assert_array_equal(r.scopes["position"][k], ref[k])
    assert r.stats["steps"] > 0 and r.stats["evaluations"] >= r.stats["steps"]
    assert r.solver["method"] == "dopri5"
    assert r.ok and r.t == 10.0 and r.wall_time > 0 and r.setup_time > 0


def test_vector_and_expression_settings_match_cli(tmp_path):
    path = "diagrams/puma560/pid.yaml"
    r = blocksim.load(path).run(set={"ctrl.kp[0]": 250.0, "ctrl.kd": [30, 40, 20]}, t_end=1)
    cli("run", path, "--set", "ctrl.kp[0]=250.0", "--set", "ctrl.kd=[30, 40, 20]", "--t-end", 1,
        "--out", tmp_path, "-q")
    for name in r.scopes:
        ref = read_csv(tmp_path / (name + ".csv"))
        for k in ref:
            np.testing.assert_array_equal(r.scopes[name][k], ref[k])
    e = blocksim.load(MSD).run(set={"k": "2*$m + 1"}, t_end=2)  # an expression, as --set takes it
    f = blocksim.load(MSD).run(set={"k": 3.0}, t_end=2)
    np.testing.assert_array_equal(e.scopes["position"]["x"], f.scopes["position"]["x"])


def test_scopes_are_views_of_the_run_buffer():
    r = blocksim.load(MSD).run(t_end=1, solver="rk4", dt=1e-2)
    s = r.scopes["position"]
    x, t = s["x"], s["t"]
    assert not x.flags.writeable and not x.flags.owndata
    # Both columns view one buffer, rows of 3 doubles: no copy was made.
    assert x.strides == (24,) and x.__array_interface__["data"][0] - t.__array_interface__["data"][0] == 8
    assert r.scopes["scope"] is s  # by block name too
    with pytest.raises(ValueError):
        x[0] = 1.0
    expected = x.copy()
    del r, s
    gc.collect()
    np.testing.assert_array_equal(x, expected)  # the array keeps the run's buffer alive


def test_loads_from_text_and_unknown_scope():
    text = open(MSD, encoding="utf-8").read()
    d = blocksim.loads(text)
    r = d.run(set={"k": 4}, t_end=3)
    ref = blocksim.load(MSD).run(set={"k": 4}, t_end=3)
    np.testing.assert_array_equal(r.scopes["position"]["x"], ref.scopes["position"]["x"])
    with pytest.raises(KeyError, match="position"):
        r.scopes["positon"]
