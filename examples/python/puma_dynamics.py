"""The PUMA 560's dynamics from Python: gravity load over a grid of shoulder and elbow angles in one batched
call, and a check of the identities a user would try first.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/puma_dynamics.py
"""
import numpy as np

import blocksim

arm = blocksim.robot("puma560")
print(arm)

# Gravity load of joints 2 and 3 over a 50 x 50 grid of (q2, q3), the other joints at qn: one call.
q2, q3 = np.meshgrid(np.linspace(-np.pi / 2, np.pi / 2, 50), np.linspace(-np.pi, np.pi, 50))
q = np.tile(arm.qn, (q2.size, 1))
q[:, 1], q[:, 2] = q2.ravel(), q3.ravel()
g = arm.gravload(q)
print("largest gravity load: joint 2 %.1f N m, joint 3 %.1f N m" % (abs(g[:, 1]).max(), abs(g[:, 2]).max()))

# rne with zero rates is the gravity load; forward dynamics inverts rne; M is symmetric positive definite.
qd, qdd = np.full(6, 0.5), np.linspace(-1, 1, 6)
tau = arm.rne(arm.qn, qd, qdd)
assert np.allclose(arm.rne(arm.qn), arm.gravload(arm.qn))
assert np.allclose(arm.fdyn(arm.qn, qd, tau), qdd)
M = arm.inertia(arm.qn)
assert np.allclose(M, M.T) and np.all(np.linalg.eigvalsh(M) > 0)

# Every inverse-kinematics branch of one pose.
T = arm.fkine(arm.qn)
for branch, qb in arm.ikine(T, config="all").items():
    print("%s  %s" % (branch, np.array2string(qb, precision=3, suppress_small=True)))
