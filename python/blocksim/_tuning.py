"""Tuning, sweeps and studies (the package layer over _blocksim._tune, _sweep, _study)."""
import os

import numpy as np

from . import _blocksim


def _table(path):
    """A CSV file with a header as {column: 1-D array} (numbers where a column is numeric)."""
    with open(path, encoding="utf-8") as f:
        header = f.readline().rstrip("\n").split(",")
        rows = [line.rstrip("\n").split(",") for line in f if line.strip()]
    out = {}
    for i, name in enumerate(header):
        column = [r[i] if i < len(r) else "" for r in rows]
        try:
            out[name] = np.array([float(v) if v != "" else np.nan for v in column])
        except ValueError:
            out[name] = np.array(column)
    return out


class TuneResult:
    """What blocksim.tune found.

    best         {tunable: value}, the best point in the spec's order
    objective    its objective value
    history      {"iteration", "best", "mean", "worst", "evaluations", "failures", "seconds"}: arrays,
                 one entry per iteration (convergence.csv)
    out_dir      the folder with best.yaml, convergence.csv and the best run's scopes
    iterations, evaluations, failures, summary (the text `blocksim tune` prints)
    """

    def __init__(self, d):
        self.best = dict(zip(d["names"], d["best"]))
        self.objective = d["objective"]
        self.iterations = d["iterations"]
        self.evaluations = d["evaluations"]
        self.failures = d["failures"]
        self.out_dir = d["out_dir"]
        self.summary = d["summary"]
        self.history = _table(os.path.join(self.out_dir, "convergence.csv"))

    def __repr__(self):
        return "<blocksim.TuneResult objective=%.6g after %d iterations>" % (self.objective, self.iterations)


class SweepResult:
    """What blocksim.sweep ran: `table` is sweep.csv as {column: array} (the axes, then each objective
    term, the total, ok); runs, failed, undefined are its counts; csv the file's path."""

    def __init__(self, d):
        self.runs, self.failed, self.undefined = d["runs"], d["failed"], d["undefined"]
        self.csv = d["csv"]
        self.summary = d["summary"]
        self.table = _table(self.csv)

    def __repr__(self):
        return "<blocksim.SweepResult %d runs, %d failed>" % (self.runs, self.failed)


def _opt_int(value, name):
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise TypeError("%s must be a positive int, got %r" % (name, value))
    return int(value)


def _threads(value):
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
        raise TypeError("threads must be an int >= 0 (0: all cores), got %r" % (value,))
    return int(value)


def tune(spec, threads=0, out=None, seed=None, iterations=None, particles=None, plot=False):
    """Runs a tune spec (PSO over a diagram's parameters) as `blocksim tune SPEC` does, with the GIL
    released, and returns a TuneResult. out: the output folder (default out/tune/<spec stem>/); seed,
    iterations, particles override the spec's pso settings; plot=True also draws convergence.png (gnuplot).
    The results are those of the command line with the same arguments, to the bit."""
    seed = None if seed is None else int(seed)
    d = _blocksim._tune(os.fspath(spec), "" if out is None else os.fspath(out), _threads(threads), seed,
                        _opt_int(iterations, "iterations"), _opt_int(particles, "particles"), bool(plot))
    return TuneResult(d)


def sweep(spec, threads=0, out=None, set=None):
    """Runs a sweep spec (a grid of parameter values) as `blocksim sweep SPEC` does and returns a
    SweepResult with sweep.csv as arrays. set: {target: value} fixed for every run (--set)."""
    sets = []
    for k, v in (set or {}).items():
        if isinstance(v, (list, tuple, np.ndarray)):
            v = "[" + ", ".join(repr(float(x)) for x in np.asarray(v, dtype=float).ravel()) + "]"
        elif not isinstance(v, str):
            v = repr(float(v))
        sets.append("%s=%s" % (k, v))
    d = _blocksim._sweep(os.fspath(spec), "" if out is None else os.fspath(out), _threads(threads), sets)
    return SweepResult(d)


def study(path, out=None, quick=False, threads=0, only=None, figures=True):
    """Runs a study file as `blocksim study` does (tune, run, sweep, measure, figures, report) and
    returns {"out_dir", "metrics" (metrics.csv as arrays), "report" (the path of report.md), "warnings"}."""
    d = _blocksim._study(os.fspath(path), "" if out is None else os.fspath(out), _threads(threads), bool(quick),
                         list(only or []), bool(figures))
    out_dir = d["out_dir"]
    return {"out_dir": out_dir, "metrics": _table(os.path.join(out_dir, "metrics.csv")),
            "report": os.path.join(out_dir, "report.md"), "warnings": d["warnings"]}
