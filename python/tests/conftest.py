"""Shared fixtures: the source tree (every test runs from it, as ctest starts them) and the blocksim program
the results are compared with (BLOCKSIM_BINARY, set by CTest; build/bin/blocksim otherwise)."""
import os
import subprocess

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BINARY = os.environ.get("BLOCKSIM_BINARY", os.path.join(ROOT, "build", "bin", "blocksim"))


@pytest.fixture(autouse=True)
def _in_source_tree(monkeypatch):
    monkeypatch.chdir(ROOT)


def cli(*args, check=True):
    """Runs the blocksim program; returns the CompletedProcess (text)."""
    p = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, cwd=ROOT)
    if check and p.returncode != 0:
        raise AssertionError("blocksim %s failed (%d):\n%s" % (" ".join(map(str, args)), p.returncode, p.stderr))
    return p


def read_csv(path):
    """A scope CSV as {column: array}, the numbers parsed exactly (shortest round-trip text)."""
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip().split(",")
        rows = [[float(v) for v in line.strip().split(",")] for line in f if line.strip()]
    table = np.array(rows).reshape(len(rows), len(header))
    return {name: table[:, i] for i, name in enumerate(header)}


def rows_of(text):
    """`blocksim robot` output (comma-separated rows) as a 2-D array."""
    return np.array([[float(v) for v in line.split(",")] for line in text.strip().splitlines()])
