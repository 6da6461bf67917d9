"""Tuning, sweeps and studies (the package layer over _blocksim._tune, _sweep, _study)."""
import math
import numbers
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

    best         {tunable: value}, the best point in the spec's (or params') order
    objective    its objective value
    history      {"iteration", "best", "mean", "worst", "evaluations", "failures", "seconds"}: arrays,
                 one entry per iteration (convergence.csv)
    out_dir      the folder with best.yaml and convergence.csv (a spec: also the best run's scopes); None
                 for a Python objective without out=
    interrupted  True when a progress callback's False (or Ctrl-C) stopped the swarm early: `best` is the
                 best so far
    iterations, evaluations, failures, summary (the text `blocksim tune` prints; "" for a Python objective)
    """

    def __init__(self, d, history=None):
        self.best = dict(zip(d["names"], d["best"]))
        self.objective = d["objective"]
        self.iterations = d["iterations"]
        self.evaluations = d["evaluations"]
        self.failures = d["failures"]
        self.out_dir = d["out_dir"]
        self.summary = d.get("summary", "")
        self.interrupted = d.get("interrupted", False)
        if history is None:
            history = _table(os.path.join(self.out_dir, "convergence.csv"))
        self.history = history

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


def _progress(progress):
    if progress is not None and not callable(progress):
        raise TypeError("progress must be callable (or None), got %r" % (progress,))
    return progress


def tune(spec, threads=0, out=None, seed=None, iterations=None, particles=None, plot=False, progress=None,
         *, params=None, objective=None, set=None, t_end=None, solver=None, dt=None, penalty=1.0e6):
    """Tunes a diagram's parameters with the tuner's particle swarm (`blocksim tune`) and returns a
    TuneResult (best, objective, history as arrays).

    Two forms:

    tune(SPEC, ...) runs a tune spec file as `blocksim tune SPEC` does, with the GIL released; the results
        are those of the command line with the same arguments, to the bit. out: the output folder
        (default out/tune/<spec stem>/); seed, iterations, particles override the spec's pso settings;
        plot=True also draws convergence.png (gnuplot).

    tune(DIAGRAM, params={name: (lower, upper), ...}, objective=fn, ...) tunes a Diagram (or a diagram
        file) against a Python objective. A name is what run(set=...) takes ("k", "ctrl.kp[0]"); a bound
        (lower, upper, "log") searches log(x), for gains spanning decades. fn(scopes) gets each run's
        scopes, as Result.scopes gives them ({scope: {"t": array, label: array}}, read-only views), and
        returns a finite real number to minimise. The swarm's settings are the tune spec's defaults
        (inertia PSO, w 0.9 -> 0.4, c1 = c2 = 2, vmax 0.2) with seed (default 1), iterations (100),
        particles (20) and penalty (1e6, what a failed run costs; fn is not called for it). set: fixed
        settings for every run; t_end, solver, dt as in Diagram.run; out: a folder for best.yaml and
        convergence.csv (default: none written). Each iteration's runs go in parallel on `threads`
        threads without the GIL, then fn is called with the GIL held, one run at a time, in particle
        order: slower than a spec's built-in objectives, which never wait for Python. A function that
        computes what a built-in objective computes gives the same best point and value for the same
        seed. If fn raises, the tuning stops after that iteration and the exception is raised (with a
        note naming the point); a value that is not a real number raises TypeError, NaN or infinity
        ValueError.

    progress(iteration, best, info) is called after every iteration (with the GIL) with the iteration
    (1-based), the best objective so far and info = {"iterations" (planned), "best_position" {name: value},
    "swarm_best", "mean", "worst" (this iteration's evaluations that ran to the end), "evaluations",
    "failures" (so far), "seconds"}. If it returns False the swarm stops there (the result's interrupted is
    True; a spec's checkpoint lets `blocksim tune --resume` continue); if it raises, the swarm stops
    cleanly (a spec's files written) and the exception is raised. Ctrl-C stops it after the current
    iteration (a Python objective's runs at once) with KeyboardInterrupt.
    """
    progress = _progress(progress)
    if objective is None:
        if params is not None:
            raise TypeError("params= goes with objective= (a Python objective); a spec names its tunables")
        seed = None if seed is None else int(seed)
        d = _blocksim._tune(os.fspath(spec), "" if out is None else os.fspath(out), _threads(threads), seed,
                            _opt_int(iterations, "iterations"), _opt_int(particles, "particles"), bool(plot),
                            progress)
        return TuneResult(d)
    return _tune_objective(spec, params, objective, threads, out, seed, iterations, particles, progress, set,
                           t_end, solver, dt, penalty)


def _bounds(params):
    if not isinstance(params, dict) or not params:
        raise TypeError("params must be a non-empty dict {name: (lower, upper)} or {name: (lower, upper, "
                        "'log')}, got %r" % (params,))
    names, lower, upper, log = [], [], [], []
    for name, b in params.items():
        if not isinstance(name, str):
            raise TypeError("params: a name is a str, got %r" % (name,))
        if isinstance(b, (str, bytes)) or not isinstance(b, (tuple, list)) or len(b) not in (2, 3) \
                or (len(b) == 3 and b[2] not in ("log", "linear")):
            raise TypeError("params[%r] must be (lower, upper) or (lower, upper, 'log'), got %r" % (name, b))
        lo, hi = (_number(v, "params[%r]" % name) for v in b[:2])
        names.append(name)
        lower.append(lo)
        upper.append(hi)
        log.append(len(b) == 3 and b[2] == "log")
    return names, lower, upper, log


def _number(v, where):
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real):
        raise TypeError("%s: a bound is a number, got %r" % (where, v))
    v = float(v)
    if not math.isfinite(v):
        raise ValueError("%s: a bound must be finite, got %r" % (where, v))
    return v


def _objective_value(value, point):
    """fn's return value as a float, or a TypeError/ValueError that says what was wrong and where."""
    if isinstance(value, np.ndarray) and value.shape == () and value.dtype.kind in "iuf":
        value = value[()]
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError("the objective must return a real number, got %s %r at %s"
                        % (type(value).__name__, value, point))
    value = float(value)
    if not math.isfinite(value):
        raise ValueError("the objective returned %r at %s: return a finite number (a large one to reject the "
                         "point) or raise" % (value, point))
    return value


def _tune_objective(diagram, params, objective, threads, out, seed, iterations, particles, progress, set,
                    t_end, solver, dt, penalty):
    from ._diagram import Diagram, Result, load
    if not isinstance(diagram, Diagram):
        diagram = load(diagram)
    if not callable(objective):
        raise TypeError("objective must be callable: fn(scopes) -> float, got %r" % (objective,))
    names, lower, upper, log = _bounds(params)

    def call(core, point):
        try:
            value = objective(Result(core).scopes)
        except BaseException as e:
            e.add_note("blocksim.tune: raised by the objective at %s" % point)
            raise
        return _objective_value(value, point)

    d = _blocksim._tune_objective(diagram._core, names, lower, upper, log, set, call, progress, _threads(threads),
                                  1 if seed is None else int(seed), _opt_int(iterations, "iterations") or 100,
                                  _opt_int(particles, "particles") or 20, _number(penalty, "penalty"), t_end,
                                  solver, dt, "" if out is None else os.fspath(out))
    return TuneResult(d, {k: np.array(v) for k, v in d["history"].items()})


def sweep(spec, threads=0, out=None, set=None, progress=None):
    """Runs a sweep spec (a grid of parameter values) as `blocksim sweep SPEC` does and returns a
    SweepResult with sweep.csv as arrays. set: {target: value} fixed for every run (--set).

    progress(done, best, info) is called after every chunk of runs (a few per thread) with the runs done,
    the best total so far (None while no run succeeded) and info = {"runs" (all), "failed" (so far)}. Its
    return value is ignored (a sweep stopped early writes nothing); if it raises, the sweep stops and the
    exception is raised. Ctrl-C stops it after the current chunk with KeyboardInterrupt."""
    sets = []
    for k, v in (set or {}).items():
        if isinstance(v, (list, tuple, np.ndarray)):
            v = "[" + ", ".join(repr(float(x)) for x in np.asarray(v, dtype=float).ravel()) + "]"
        elif not isinstance(v, str):
            v = repr(float(v))
        sets.append("%s=%s" % (k, v))
    progress = _progress(progress)
    report = None if progress is None else (lambda done, best, info: [progress(done, best, info), None][1])
    d = _blocksim._sweep(os.fspath(spec), "" if out is None else os.fspath(out), _threads(threads), sets, report)
    if d["interrupted"]:  # a SIGINT whose Python handler raised nothing
        raise KeyboardInterrupt("the sweep was interrupted: no sweep.csv written")
    return SweepResult(d)


def study(path, out=None, quick=False, threads=0, only=None, figures=True):
    """Runs a study file as `blocksim study` does (tune, run, sweep, measure, figures, report) and
    returns {"out_dir", "metrics" (metrics.csv as arrays), "report" (the path of report.md), "warnings"}."""
    d = _blocksim._study(os.fspath(path), "" if out is None else os.fspath(out), _threads(threads), bool(quick),
                         list(only or []), bool(figures))
    out_dir = d["out_dir"]
    return {"out_dir": out_dir, "metrics": _table(os.path.join(out_dir, "metrics.csv")),
            "report": os.path.join(out_dir, "report.md"), "warnings": d["warnings"]}
