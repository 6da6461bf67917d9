"""Errors from Python: InputError with the location the command line prints, RunError with the block and
the time, and clear TypeErrors/ValueErrors for what a new user might pass; the interpreter lives on."""
import re

import numpy as np
import pytest

import blocksim
from conftest import cli

MSD = "diagrams/examples/mass_spring_damper.yaml"

BAD = """name: bad
solver: {method: rk4, t_end: 1.0}
blocks:
  - {name: src, type: constant, params: {value: 1.0}}
  - {name: g,   type: gian,     params: {k: 2.0}}
connections:
  - src -> g
"""

GROWS = """name: grows
solver: {method: rk4, t_end: 5.0, dt: 0.001}
blocks:
  - {name: x, type: integrator, params: {x0: 1.0}}
  - {name: fast, type: gain, params: {k: 1000.0}}
  - {name: scope, type: scope, params: {file: x.csv, labels: [x]}}
connections:
  - x -> fast
  - fast -> x
  - x -> scope.u1
"""


def cli_location(path):
    p = cli("validate", path, check=False)
    assert p.returncode == 2
    m = re.match(r"(.+?):(\d+):(\d+): error: (.*)", p.stderr.splitlines()[0])
    return m.group(1), int(m.group(2)), int(m.group(3)), m.group(4), p.stderr.strip()


def test_input_error_carries_the_cli_location(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(BAD)
    with pytest.raises(blocksim.InputError) as info:
        blocksim.load(path)
    e = info.value
    file, line, col, message, printed = cli_location(path)
    assert (e.file, e.line, e.column, e.message) == (file, line, col, message)
    assert (e.line, e.column) == (5, 23)  # the type: value `gian`
    assert "did you mean 'gain'?" in " ".join(e.notes)
    assert str(e) == printed  # what the command line prints, notes included
    assert isinstance(e, ValueError)


def test_loads_names_the_text():
    with pytest.raises(blocksim.InputError) as info:
        blocksim.loads(BAD, name="mine.yaml")
    assert (info.value.file, info.value.line, info.value.column) == ("mine.yaml", 5, 23)
    assert str(info.value).startswith("mine.yaml:5:23: error:")


def test_missing_file_and_unknown_parameter():
    with pytest.raises(blocksim.InputError, match="no_such.yaml"):
        blocksim.load("diagrams/no_such.yaml")
    d = blocksim.load(MSD)
    with pytest.raises(blocksim.InputError) as info:
        d.run(set={"kk": 4})
    assert "has no parameter 'kk'" in info.value.message and info.value.file == "set['kk']"
    assert "did you mean 'k'?" in info.value.notes
    with pytest.raises(blocksim.InputError, match="did you mean 'spring'"):
        d.run_many([{"sprin.k": 1}])
    with pytest.raises(blocksim.InputError, match="rk5") as info:
        d.run(solver="rk5")
    assert any("rk4" in n for n in info.value.notes) or "rk4" in str(info.value)


def test_run_error_names_block_and_time(tmp_path):
    d = blocksim.loads(GROWS)
    with pytest.raises(blocksim.RunError) as info:
        d.run()
    e = info.value
    assert e.block in ("x", "fast")
    assert 0.1 < e.time < 0.5  # e^(1000 t) passes 1e100 at t = 0.23
    assert e.result is not None and not e.result.ok
    assert len(e.result.scopes["x"]["t"]) > 10  # the rows up to the failure
    # The same failure without raising, from run_many.
    (r,) = d.run_many([{}], raise_on_failure=False)
    assert not r.ok and r.t == e.time


@pytest.mark.parametrize("kwargs, error, text", [
    ({"set": {"k": None}}, TypeError, "set\\['k'\\]"),
    ({"set": {"k": float("nan")}}, ValueError, "not finite"),
    ({"set": {"k": True}}, TypeError, "bool"),
    ({"set": "k=4"}, TypeError, "dict"),
    ({"set": {4: 1.0}}, TypeError, "keys"),
    ({"set": {"k": {"a": 1}}}, TypeError, "dict"),
    ({"t_end": "10"}, TypeError, "t_end must be a number"),
    ({"t_end": float("inf")}, ValueError, "finite"),
    ({"dt": [1e-3]}, TypeError, "dt"),
    ({"solver": 4}, TypeError, "solver"),
    ({"t_end": -1.0}, blocksim.InputError, "t_end"),
])
def test_bad_run_arguments(kwargs, error, text):
    d = blocksim.load(MSD)
    with pytest.raises(error, match=text):
        d.run(**kwargs)
    assert d.run(t_end=0.5).ok  # the interpreter and the diagram live on


def test_strings_for_numbers_are_expressions_as_on_the_command_line():
    d = blocksim.load(MSD)
    a = d.run(set={"k": "4"}, t_end=1).scopes["position"]["x"]
    b = d.run(set={"k": 4.0}, t_end=1).scopes["position"]["x"]
    np.testing.assert_array_equal(a, b)
    with pytest.raises(blocksim.InputError):
        d.run(set={"k": "four"}, t_end=1)


def test_bad_run_many_arguments():
    d = blocksim.load(MSD)
    with pytest.raises(TypeError, match="list of settings"):
        d.run_many({"k": 1})
    with pytest.raises(TypeError, match="settings\\[1\\]"):
        d.run_many([{"k": 1}, 5])
    with pytest.raises(TypeError):
        d.run_many([{}], threads=-1)
    with pytest.raises(TypeError, match="str"):
        blocksim.loads(b"name: x")
