"""Runs release the GIL, and run_many on the tuner's pool equals sequential runs to the bit."""
import threading
import time

import numpy as np

import blocksim

PID = "diagrams/puma560/pid.yaml"


def test_run_releases_the_gil():
    d = blocksim.load("diagrams/puma560/ismc_6dof.yaml")
    done = {}

    def long_run():
        done["result"] = d.run(t_end=200)  # about 0.7 s on an idle core

    t = threading.Thread(target=long_run)
    start = time.perf_counter()
    t.start()
    # While the other thread simulates, this one keeps running Python: 10 short sleeps (some 10 ms in all,
    # against the run's 0.7 s). Were the GIL held through the run, this loop could only finish after it.
    ticks = 0
    for _ in range(10):
        time.sleep(0.001)
        ticks += 1
    loop_end = time.perf_counter()
    alive = t.is_alive()
    t.join()
    run_end = time.perf_counter()
    assert ticks == 10
    assert alive, "the main thread's loop ended only after the run (%.3f s vs %.3f s)" % (
        loop_end - start, run_end - start)
    assert done["result"].ok


def test_two_threads_overlap_in_time():
    d = blocksim.load("diagrams/puma560/ismc_6dof.yaml")
    spans = [None, None]

    def work(i):
        r = d.run(t_end=60)
        t1 = time.perf_counter()
        # the simulation's own interval: it ended at t1 (within microseconds) and took r.wall_time
        spans[i] = (t1 - r.wall_time, t1)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    (a0, a1), (b0, b1) = spans
    assert max(a0, b0) < min(a1, b1), "the two runs did not overlap: %s" % spans


def test_run_many_equals_sequential_to_the_bit():
    d = blocksim.load(PID)
    settings = [{"ctrl.kp[0]": kp, "ctrl.kd[1]": kd} for kp in (100.0, 400.0) for kd in (20.0, 60.0)]
    batch = d.run_many(settings, threads=2, t_end=2)
    assert len(batch) == 4
    for s, r in zip(settings, batch):
        ref = d.run(set=s, t_end=2)
        assert list(r.scopes) == list(ref.scopes)
        for name in ref.scopes:
            for col in ref.scopes[name]:
                np.testing.assert_array_equal(r.scopes[name][col], ref.scopes[name][col])
    # order is kept: the runs differ
    assert not np.array_equal(batch[0].scopes["joints"]["q1"], batch[2].scopes["joints"]["q1"])
