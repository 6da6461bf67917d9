"""Diagrams and their runs (the package layer over _blocksim._Diagram and _blocksim._Result)."""
import os
import tempfile

from . import _blocksim


class Result:
    """One finished run of a diagram.

    scopes     {scope: {"t": array, label: array, ...}}: every scope's log as read-only 1-D float64 arrays,
               views of the run's own buffer (no copy). A scope is named by its CSV file without ".csv"
               (the key `blocksim run` writes it under); its block name works too.
    final      {scope: {label: last value}}: what `blocksim run` prints as "final".
    stats      the solver's counts, the names `blocksim run --stats` prints.
    wall_time  seconds the simulation took (set-up excluded).
    setup_time seconds building the run's Context before it.
    t          the time reached (t_end unless the run failed).
    """

    def __init__(self, core):
        self._core = core
        self._scopes = None

    @property
    def ok(self):
        """True when the run reached t_end."""
        return self._core.ok

    @property
    def message(self):
        """Why the run failed ("" when it did not)."""
        return self._core.message

    @property
    def t(self):
        """The time the run reached."""
        return self._core.t

    @property
    def wall_time(self):
        """Wall-clock seconds of the simulation itself."""
        return self._core.wall_time

    @property
    def setup_time(self):
        """Wall-clock seconds of building the run's Context (its blocks, parameters, logs) before it."""
        return self._core.setup_time

    @property
    def stats(self):
        """Solver counts: steps, error_test_failures, evaluations, jacobians, events, solve_seconds, ..."""
        return self._core.stats

    @property
    def solver(self):
        """The solver settings the run used (method, t_end, dt, log_dt, rtol, atol, max_step)."""
        return self._core.solver

    @property
    def scopes(self):
        """{scope: {"t": array, label: array}} (read-only views of the run's logs, no copy)."""
        if self._scopes is None:
            self._scopes = _Scopes()
            for file, block, labels, table in self._core._logs():
                name = file[:-4] if file.endswith(".csv") else file
                columns = {"t": table[:, 0]}
                for i, label in enumerate(labels):
                    columns[label] = table[:, i + 1]
                self._scopes[name] = columns
                self._scopes._blocks[block] = name
        return self._scopes

    @property
    def final(self):
        """{scope: {label: value at the last row}}."""
        out = {}
        for name, columns in self.scopes.items():
            out[name] = {k: float(v[-1]) for k, v in columns.items() if k != "t" and len(v)}
        return out

    def to_csv(self, dir):
        """Writes every scope as `blocksim run --out DIR` does (the same files, the same bytes); returns
        their paths. A failed run's files are FILE.partial, as the command line leaves them."""
        return self._core._to_csv(os.fspath(dir))

    def __repr__(self):
        state = "ok" if self.ok else "failed at t=%g" % self.t
        return "<blocksim.Result %s, scopes %s, %.3g s>" % (state, list(self.scopes), self.wall_time)


def _raising(call):
    """call(), with a RunError's partial result handed over as a Result."""
    try:
        return call()
    except _blocksim.RunError as e:
        if e.result is not None and not isinstance(e.result, Result):
            e.result = Result(e.result)
        raise


class _Scopes(dict):
    """A dict of scopes by CSV name that also finds a scope by its block name."""

    def __init__(self):
        super().__init__()
        self._blocks = {}

    def __missing__(self, key):
        if key in self._blocks:
            return self[self._blocks[key]]
        raise KeyError("no scope %r; the scopes: %s" % (key, ", ".join(self)))


class Diagram:
    """A loaded and compiled diagram (blocksim.load). Running it never recompiles unless a setting
    given to run() asks for it, and one Diagram may be run from many threads at once."""

    def __init__(self, core, text_dir=None):
        self._core = core
        self._text_dir = text_dir  # the folder of a diagram given as text (loads), kept while it lives

    @property
    def name(self):
        """The diagram's name (its `name:`)."""
        return self._core.name

    @property
    def file(self):
        """The file it was loaded from."""
        return self._core.file

    @property
    def solver(self):
        """The file's solver settings: {method, t_end, dt, log_dt, rtol, atol, max_step}."""
        return self._core.solver

    @property
    def blocks(self):
        """The flattened blocks: a list of {name, type, inputs, outputs, input_widths, output_widths}."""
        return self._core.blocks

    @property
    def parameters(self):
        """The diagram parameters and their values: {name: float, array or str}."""
        return self._core.parameters

    def validate(self):
        """Checks the solver settings against the diagram as `blocksim validate` does (raises InputError);
        returns the warnings (a list of str)."""
        return self._core.validate()

    def run(self, set=None, t_end=None, solver=None, dt=None):
        """Simulates once and returns a Result.

        set     {target: value}: "k" (a diagram parameter), "ctrl.kp" (a block parameter), "ctrl.kp[0]"
                (one element); a value is a number, a list/array, or an expression string ("1/$m"), as
                `blocksim run --set` takes them (the diagram is compiled again with them, so they may
                change widths).
        t_end   end time [s]; solver: "euler", "rk4", "dopri5", "bdf" or "adams"; dt: the step [s].

        The GIL is released while it runs, so Python threads run diagrams in parallel. Raises RunError
        (e.block, e.time, e.result) when the simulation fails and InputError for a bad setting. Ctrl-C
        (SIGINT) on the main thread stops the run within milliseconds and raises KeyboardInterrupt.
        """
        return _raising(lambda: Result(self._core.run(set, t_end, solver, dt)))

    def run_many(self, settings, threads=0, t_end=None, solver=None, dt=None, raise_on_failure=True):
        """Runs once per dict of `settings` on the tuner's thread pool (`threads` 0: all cores) and returns
        the Results in the order of `settings`, each the same to the bit as run() with that dict. The
        settings may not change widths (the compiled diagram is shared). With raise_on_failure=False a
        failed run is a Result whose ok is False instead of a RunError. Ctrl-C stops every run at once and
        raises KeyboardInterrupt."""
        return _raising(lambda: [Result(c) for c in self._core.run_many(settings, threads, t_end, solver, dt,
                                                                        raise_on_failure)])

    def __repr__(self):
        return "<blocksim.Diagram %r from %r, %d blocks>" % (self.name, self.file, len(self.blocks))


def load(path, set=None):
    """Loads, flattens and compiles a diagram file (YAML), with `set` ({target: value}) applied before
    compiling like `blocksim run --set`. Raises InputError at the file's line and column for bad input,
    FileNotFoundError-like InputError for a missing file."""
    return Diagram(_blocksim._Diagram(os.fspath(path), set))


def loads(text, set=None, name="diagram.yaml"):
    """Loads a diagram from YAML text. It is written to a private temporary folder (kept while the
    Diagram lives), so files it names by relative paths are not found: give those as absolute paths.
    Error locations name the text as `name`."""
    if not isinstance(text, str):
        raise TypeError("loads takes the YAML text as a str, got %s" % type(text).__name__)
    folder = tempfile.TemporaryDirectory(prefix="blocksim-")
    path = os.path.join(folder.name, name)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    try:
        return Diagram(_blocksim._Diagram(path, set), text_dir=folder)
    except _blocksim.InputError as e:
        if e.file == path:
            e.file = name
            e.args = (str(e).replace(path, name),)
        raise
