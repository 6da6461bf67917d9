"""Robot models (the package layer over _blocksim._Robot), named as in the Robotics Toolbox for Python."""
import os

import numpy as np

from . import _blocksim

_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))


class Robot:
    """A serial-link robot model (a robot file, diagrams/robots/README.md).

    Every function takes one state as 1-D arrays of n joint values (lists work too) or a batch as N x n
    arrays, which gives N results in one call (1-D arguments are then used for every row). The dynamics
    run on the code the build generated for the shipped robots where the model is one of them
    (`generated`), otherwise on the generic kernels. Joint angles in rad, SI units throughout.
    """

    def __init__(self, core):
        self._core = core

    @property
    def name(self):
        """The model's name."""
        return self._core.name

    @property
    def n(self):
        """The number of joints."""
        return self._core.n

    @property
    def generated(self):
        """True when the dynamics run on the build's generated code for this model."""
        return self._core.generated

    @property
    def configs(self):
        """The named configurations of the robot file: {name: joint angles} (qz, qr, qn, ...); each is
        also an attribute (arm.qn)."""
        return self._core.configs

    @property
    def gravity(self):
        """Gravitational acceleration in the base frame [m/s^2]."""
        return self._core.gravity

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        configs = self._core.configs
        if name in configs:
            return configs[name]
        raise AttributeError("robot %r has no attribute or configuration %r (configurations: %s)"
                             % (self._core.name, name, ", ".join(configs) or "none"))

    def fkine(self, q):
        """The world <- tool pose at q: a 4 x 4 homogeneous matrix (N x 4 x 4 for a batch)."""
        return self._core.fkine(q)

    def ikine(self, T, config="lun", q0=None):
        """Joint angles reaching the pose T (4 x 4, or N x 4 x 4).

        For a PUMA-like arm the closed form of the branch `config` (l/r arm, u/d elbow, n/f wrist, as the
        toolbox's ikine_a), config="all" gives {branch: q} for every branch that reaches T. Other arms use
        damped least squares from q0 (default zeros). Raises ValueError when T is out of reach or singular.
        """
        if config == "all":
            out = {}
            for branch in ("lun", "luf", "ldn", "ldf", "run", "ruf", "rdn", "rdf"):
                try:
                    out[branch] = self._core.ikine(T, branch, q0)
                except ValueError:
                    continue
            return out
        if not isinstance(config, str):
            raise TypeError("config must be a str such as 'lun', got %s" % type(config).__name__)
        return self._core.ikine(T, config, q0)

    def jacob0(self, q):
        """The 6 x n Jacobian in the base frame, rows [v; w] (N x 6 x n for a batch)."""
        return self._core.jacob0(q)

    def rne(self, q, qd=None, qdd=None):
        """Inverse dynamics: tau = M(q) qdd + C(q, qd) qd + g(q) + F(qd) (friction included; qd and qdd
        default to zeros)."""
        qd = np.zeros(self.n) if qd is None else qd
        qdd = np.zeros(self.n) if qdd is None else qdd
        return self._core.rne(q, qd, qdd)

    def inertia(self, q):
        """The n x n inertia matrix M(q), motor inertias included."""
        return self._core.inertia(q)

    def coriolis(self, q, qd):
        """The n x n Coriolis matrix C(q, qd), with C qd the Coriolis and centripetal torques (as the
        toolbox's coriolis; computed from finite differences of M, for analysis)."""
        return self._core.coriolis(q, qd)

    def coriolis_torque(self, q, qd):
        """C(q, qd) qd, the Coriolis and centripetal torques (what `blocksim robot ... coriolis` prints)."""
        return self._core.coriolis_torque(q, qd)

    def gravload(self, q):
        """The gravity load g(q): the torque that holds the arm still at q."""
        return self._core.gravload(q)

    def friction(self, qd):
        """Drive friction F(qd) on the link side (viscous and Coulomb; zero at qd = 0)."""
        return self._core.friction(qd)

    def fdyn(self, q, qd, tau):
        """Forward dynamics: qdd = M(q)^-1 (tau - C(q, qd) qd - g(q) - F(qd)). Raises ValueError where M is
        not positive definite."""
        return self._core.fdyn(q, qd, tau)

    def accel(self, q, qd, tau):
        """The toolbox's name of fdyn."""
        return self._core.fdyn(q, qd, tau)

    def __repr__(self):
        return "<blocksim.Robot %r, %d joints%s>" % (self.name, self.n, ", generated dynamics" if self.generated else "")


def robot(name, rigid=False, generic=False):
    """Loads a robot model: a robot file path, or a name ("puma560", "puma560_paper") looked up as
    `blocksim robot` does (robots/ and diagrams/robots/ of the working directory and the folders above it,
    then the robot files shipped with the package). rigid=True leaves motor inertia and friction out;
    generic=True computes with the generic kernels even where the build generated code for the model.
    Raises InputError (with "did you mean") for an unknown name or a bad file."""
    if not isinstance(name, (str, os.PathLike)):
        raise TypeError("robot takes a robot name or file path, got %s" % type(name).__name__)
    return Robot(_blocksim._Robot(os.fspath(name), _PACKAGE_DIR, bool(rigid), bool(generic)))
