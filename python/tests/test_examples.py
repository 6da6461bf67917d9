"""The scripts of examples/python run as written (so they cannot rot), each in a fresh interpreter."""
import os
import subprocess
import sys

import pytest

from conftest import ROOT

EXAMPLES = os.path.join(ROOT, "examples", "python")


def run(script, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *map(str, args)], capture_output=True,
                          text=True, env=env, cwd=ROOT, timeout=300)


def test_every_example_is_tested():
    assert sorted(f for f in os.listdir(EXAMPLES) if f.endswith(".py")) == ["montecarlo_ismc.py", "puma_dynamics.py", "sweep_damping.py",
                                                                                   "tune_pid.py"]


def test_sweep_damping(tmp_path):
    out = tmp_path / "sweep.png"
    p = run("sweep_damping.py", out)
    assert p.returncode == 0, p.stderr
    assert out.stat().st_size > 10000
    lines = [line for line in p.stdout.splitlines() if line.startswith("c = ")]
    assert len(lines) == 5
    # less damping, more overshoot
    overshoot = [float(line.split("overshoot")[1].split("%")[0]) for line in lines]
    assert overshoot == sorted(overshoot, reverse=True) and overshoot[0] > 50


def test_montecarlo_ismc(tmp_path):
    out = tmp_path / "mc.png"
    p = run("montecarlo_ismc.py", "--runs", 12, "--out", out)
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith("12 runs: MSE") and out.stat().st_size > 10000


def test_tune_pid(tmp_path):
    p = run("tune_pid.py", "--iterations", 2, "--particles", 4, "--out", tmp_path)
    assert p.returncode == 0, p.stderr
    assert "after 8 evaluations" in p.stdout and "ctrl.kd[2]" in p.stdout
    assert (tmp_path / "best.yaml").is_file() and (tmp_path / "tune_pid.png").stat().st_size > 10000


def test_puma_dynamics():
    p = run("puma_dynamics.py")
    assert p.returncode == 0, p.stderr
    assert "largest gravity load" in p.stdout and p.stdout.count("\n") >= 10


def test_readme_example_runs_as_written(tmp_path):
    with open(os.path.join(ROOT, "README.md"), encoding="utf-8") as f:
        text = f.read()
    start = text.index("<!-- python example: test_examples.py runs this block -->")
    block = text[text.index("```python\n", start) + len("```python\n"):text.index("```\n", start + 40)]
    assert 'plt.savefig("docs/img/python_sweep.png")' in block
    out = tmp_path / "readme.png"
    script = tmp_path / "readme_example.py"
    script.write_text(block.replace("docs/img/python_sweep.png", str(out)))
    p = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, cwd=ROOT, timeout=300,
                       env=dict(os.environ, MPLBACKEND="Agg"))
    assert p.returncode == 0, p.stderr
    assert "{'m': 1.0, 'c': 0.5, 'k': 2.0}" in p.stdout and out.stat().st_size > 10000
