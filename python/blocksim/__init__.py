"""blocksim from Python: load, run, sweep and tune block diagrams, and query robot models.

    import blocksim
    d = blocksim.load("diagrams/examples/mass_spring_damper.yaml")
    r = d.run(set={"k": 4.0}, t_end=20)
    x = r.scopes["position"]["x"]          # NumPy arrays, keyed by the scope's labels and "t"
    arm = blocksim.robot("puma560")
    arm.gravload(arm.qn)

Every computation is the C++ libraries' own (the extension _blocksim is a thin binding): a run from Python
gives the same numbers, to the bit, as `blocksim run` with the same settings. Bad input raises
blocksim.InputError (with file, line, column, message, notes) or a TypeError/ValueError naming the argument;
a failed simulation raises blocksim.RunError (with block, time and the partial result).
"""
from ._blocksim import InputError, RunError
from ._diagram import Diagram, Result, load, loads
from ._robot import Robot, robot
from ._tuning import SweepResult, TuneResult, study, sweep, tune

__all__ = ["InputError", "RunError", "Diagram", "Result", "load", "loads", "Robot", "robot",
           "TuneResult", "SweepResult", "tune", "sweep", "study"]
InputError.__module__ = "blocksim"
RunError.__module__ = "blocksim"
