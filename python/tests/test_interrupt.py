"""Ctrl-C during a run: SIGINT to a process inside Diagram.run, run_many or tune (a Python objective) raises
KeyboardInterrupt promptly, and the interpreter goes on working."""
import os
import signal
import subprocess
import sys
import threading
import time

import pytest

# A child that announces each long call, then reports how it ended and how long it took after the signal.
CHILD = r"""
import signal, sys, time
import blocksim
# The mass-spring-damper for a million seconds at a 1 ms step (rows every 10^4 s: little memory), about
# ten minutes of work: it ends only when interrupted.
d = blocksim.loads(open(sys.argv[1]).read().replace("log_dt: 0.01", "log_dt: 1.0e4"))
long = dict(t_end=1.0e6, solver="rk4", dt=1.0e-3)
calls = {
    "run": lambda: d.run(**long),
    "run_many": lambda: d.run_many([{}, {"k": 3.0}, {"k": 4.0}], threads=2, **long),
    # signal.signal puts Python's own C handler back (over the binding's): runs must still stop.
    "run_after_signal": lambda: (signal.signal(signal.SIGINT, signal.default_int_handler), d.run(**long)),
    "tune": lambda: blocksim.tune(d, params={"k": (1.0, 2.0)}, objective=lambda s: 0.0, particles=2,
                                  iterations=2, threads=2, **long),
}
for name in sys.argv[2:]:
    print("start", name, flush=True)
    try:
        calls[name]()
        print("finished", name, flush=True)
    except KeyboardInterrupt:
        print("interrupted", name, time.monotonic(), flush=True)
r = d.run()  # the interpreter and the diagram still work
print("after", r.ok, round(r.scopes["position"]["x"][-1], 6), flush=True)
"""


@pytest.mark.parametrize("calls", [["run", "run_many", "run_after_signal", "tune"]])
def test_sigint_interrupts_a_run(tmp_path, calls):
    script = tmp_path / "child.py"
    script.write_text(CHILD)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    p = subprocess.Popen([sys.executable, str(script), "diagrams/examples/mass_spring_damper.yaml", *calls],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    watchdog = threading.Timer(60, p.kill)  # a call that ignores the signal fails the test, not hangs it
    watchdog.start()
    try:
        for name in calls:
            assert p.stdout.readline().split() == ["start", name]
            time.sleep(0.5)  # well inside the call
            sent = time.monotonic()
            p.send_signal(signal.SIGINT)
            words = p.stdout.readline().split()
            assert words[:2] == ["interrupted", name], p.stderr.read() if p.poll() is not None else words
            assert float(words[2]) - sent < 2.0, "%s took %.2f s to stop" % (name, float(words[2]) - sent)
        after = p.stdout.readline().split()
        assert p.wait(timeout=60) == 0, p.stderr.read()
    finally:
        watchdog.cancel()
        if p.poll() is None:
            p.kill()
    # The short run's closed form is checked in test_diagram; here only that it ran to the end.
    assert after[:2] == ["after", "True"]


# A child that announces a long run just before calling it, many times: the parent's SIGINT comes at once, so
# it often lands before the call has started watching for it.
CHILD_AT_ONCE = r"""
import sys
import blocksim
d = blocksim.loads(open(sys.argv[1]).read().replace("log_dt: 0.01", "log_dt: 1.0e4"))
for _ in range(int(sys.argv[2])):
    try:
        print("start", flush=True)
        d.run(t_end=1.0e6, solver="rk4", dt=1.0e-3)
        print("finished", flush=True)
    except KeyboardInterrupt:
        print("interrupted", flush=True)
"""


def test_sigint_just_before_a_run_is_not_lost(tmp_path):
    script = tmp_path / "child.py"
    script.write_text(CHILD_AT_ONCE)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    calls = 50
    p = subprocess.Popen([sys.executable, str(script), "diagrams/examples/mass_spring_damper.yaml", str(calls)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    watchdog = threading.Timer(60, p.kill)  # a lost signal would leave the run going for minutes
    watchdog.start()
    try:
        for k in range(calls):
            assert p.stdout.readline().split() == ["start"], p.stderr.read() if p.poll() is not None else k
            p.send_signal(signal.SIGINT)
            assert p.stdout.readline().split() == ["interrupted"], "call %d: the SIGINT was lost" % k
        assert p.wait(timeout=60) == 0, p.stderr.read()
    finally:
        watchdog.cancel()
        if p.poll() is None:
            p.kill()
