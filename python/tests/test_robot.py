"""Robots from Python against `blocksim robot` (the same numbers, to the bit) and against closed forms."""
import numpy as np
import pytest

import blocksim
from conftest import cli, rows_of

Q = np.array([0.1, -0.4, 0.7, 0.3, -0.5, 0.9])
QD = np.array([0.5, -0.2, 0.3, 1.0, -0.7, 0.4])
QDD = np.array([1.0, 0.5, -0.3, 0.2, 0.8, -1.1])


def csv(v):
    return ",".join(repr(float(x)) for x in v)


@pytest.fixture(scope="module")
def puma():
    return blocksim.robot("puma560")


def test_model(puma):
    assert puma.n == 6 and puma.name == "puma560" and puma.generated
    np.testing.assert_array_equal(puma.qz, np.zeros(6))
    assert set(puma.configs) >= {"qz", "qr", "qn", "qs"}
    with pytest.raises(AttributeError, match="configurations"):
        puma.qx


@pytest.mark.parametrize("query, call", [
    ("fkine", lambda r: r.fkine(Q)),
    ("jacob0", lambda r: r.jacob0(Q)),
    ("inertia", lambda r: r.inertia(Q)),
    ("gravload", lambda r: r.gravload(Q)),
    ("rne", lambda r: r.rne(Q, QD, QDD)),
    ("coriolis", lambda r: r.coriolis_torque(Q, QD)),
    ("fdyn", lambda r: r.fdyn(Q, QD, QDD * 10)),
])
def test_equals_cli(puma, query, call):
    args = ["robot", "puma560", query, "--q", csv(Q)]
    if query in ("rne", "coriolis", "fdyn"):
        args += ["--qd", csv(QD)]
    if query == "rne":
        args += ["--qdd", csv(QDD)]
    if query == "fdyn":
        args += ["--tau", csv(QDD * 10)]
    ref = rows_of(cli(*args).stdout)
    got = np.atleast_2d(call(puma))
    np.testing.assert_array_equal(got, ref)


def test_ikine_equals_cli_and_reaches_the_pose(puma):
    T = puma.fkine(Q)
    for config in ("lun", "rdf"):
        ref = rows_of(cli("robot", "puma560", "ikine", "--config", config, "--T", *[repr(float(x)) for x in T.ravel()]).stdout)
        q = puma.ikine(T, config=config)
        np.testing.assert_array_equal(q, ref[0])
    branches = puma.ikine(T, config="all")
    assert len(branches) == 8
    for q in branches.values():
        np.testing.assert_allclose(puma.fkine(q), T, atol=1e-10)
    with pytest.raises(ValueError, match="ikine"):
        far = T.copy()
        far[0, 3] = 5.0
        puma.ikine(far)


def test_dynamics_identities(puma):
    M = puma.inertia(Q)
    np.testing.assert_array_equal(M, M.T)
    assert np.all(np.linalg.eigvalsh(M) > 0)
    np.testing.assert_allclose(puma.rne(Q), puma.gravload(Q), rtol=1e-12, atol=1e-12)
    tau = puma.rne(Q, QD, QDD)
    np.testing.assert_allclose(puma.fdyn(Q, QD, tau), QDD, rtol=1e-9, atol=1e-9)
    # rne = M qdd + C qd + g + F
    np.testing.assert_allclose(tau, M @ QDD + puma.coriolis_torque(Q, QD) + puma.gravload(Q) + puma.friction(QD),
                               rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(puma.coriolis(Q, QD) @ QD, puma.coriolis_torque(Q, QD), rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(puma.accel(Q, QD, tau), puma.fdyn(Q, QD, tau))


def test_batches_equal_single_calls(puma):
    rng = np.random.default_rng(1)
    q, qd, qdd = (rng.uniform(-1, 1, (50, 6)) for _ in range(3))
    tau = puma.rne(q, qd, qdd)
    assert tau.shape == (50, 6)
    for i in (0, 17, 49):
        np.testing.assert_array_equal(tau[i], puma.rne(q[i], qd[i], qdd[i]))
    assert puma.fkine(q).shape == (50, 4, 4) and puma.jacob0(q).shape == (50, 6, 6)
    assert puma.inertia(q).shape == (50, 6, 6)
    np.testing.assert_array_equal(puma.gravload(q)[3], puma.gravload(q[3]))
    np.testing.assert_allclose(puma.fdyn(q, qd, tau), qdd, rtol=1e-8, atol=1e-8)
    np.testing.assert_array_equal(puma.rne(q, np.zeros(6), np.zeros(6))[5], puma.rne(q[5]))  # 1-D broadcasts
    T = puma.fkine(q[:4])
    np.testing.assert_allclose(puma.fkine(puma.ikine(T)), T, atol=1e-10)


def test_generic_kernels_agree_with_generated(puma):
    generic = blocksim.robot("puma560", generic=True)
    assert not generic.generated
    np.testing.assert_allclose(generic.rne(Q, QD, QDD), puma.rne(Q, QD, QDD), rtol=1e-12, atol=1e-12)
    rigid = blocksim.robot("puma560", rigid=True)
    np.testing.assert_array_equal(rigid.friction(QD), np.zeros(6))


PLANAR = """name: planar2
gravity: [0, -9.81, 0]
links:
  - {type: revolute, a: %(l1)r, alpha: 0, d: 0, mass: %(m1)r, com: [0, 0, 0], inertia: [0, 0, 0]}
  - {type: revolute, a: %(l2)r, alpha: 0, d: 0, mass: %(m2)r, com: [0, 0, 0], inertia: [0, 0, 0]}
"""


def test_two_link_planar_arm_by_hand(tmp_path):
    l1, l2, m1, m2, g = 0.7, 0.4, 3.0, 1.5, 9.81
    path = tmp_path / "planar2.yaml"
    path.write_text(PLANAR % {"l1": l1, "l2": l2, "m1": m1, "m2": m2})
    arm = blocksim.robot(str(path))
    assert not arm.generated and arm.n == 2
    q = np.array([0.3, 0.8])
    c1, c12, c2 = np.cos(q[0]), np.cos(q[0] + q[1]), np.cos(q[1])
    np.testing.assert_allclose(arm.gravload(q), [(m1 + m2) * g * l1 * c1 + m2 * g * l2 * c12, m2 * g * l2 * c12],
                               rtol=1e-12)
    M = [[m1 * l1**2 + m2 * (l1**2 + l2**2 + 2 * l1 * l2 * c2), m2 * (l2**2 + l1 * l2 * c2)],
         [m2 * (l2**2 + l1 * l2 * c2), m2 * l2**2]]
    np.testing.assert_allclose(arm.inertia(q), M, rtol=1e-12)
    T = arm.fkine(q)
    np.testing.assert_allclose(T[:2, 3], [l1 * c1 + l2 * c12, l1 * np.sin(q[0]) + l2 * np.sin(q[0] + q[1])],
                               rtol=1e-12)


def test_bad_robot_input(puma):
    with pytest.raises(blocksim.InputError) as info:
        blocksim.robot("puma650")
    assert "did you mean 'puma560'?" in info.value.notes
    with pytest.raises(TypeError):
        blocksim.robot(560)
    with pytest.raises(ValueError, match=r"expected shape \(6,\) or \(N, 6\).*got \(3,\)"):
        puma.fkine([0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match="got \\(2, 3, 6\\)"):
        puma.gravload(np.zeros((2, 3, 6)))
    with pytest.raises(TypeError, match="numbers"):
        puma.fkine("0,0,0,0,0,0")
    with pytest.raises(TypeError, match="dtype"):
        puma.fkine(["0", "0", "0", "0", "0", "0"])
    with pytest.raises(ValueError, match="NaN"):
        puma.rne([0, 0, np.nan, 0, 0, 0])
    with pytest.raises(ValueError, match="rectangular"):
        puma.gravload([[0] * 6, [0] * 5])
    with pytest.raises(ValueError, match="different numbers of rows"):
        puma.rne(np.zeros((3, 6)), np.zeros((4, 6)), np.zeros(6))
    with pytest.raises(ValueError, match="rotation"):
        puma.ikine(np.ones((4, 4)))
    with pytest.raises(ValueError, match="4x4"):
        puma.ikine(np.eye(3))
    with pytest.raises(ValueError, match="config"):
        puma.ikine(puma.fkine(Q), config="xyz")
    # lists and ints work as arrays do
    np.testing.assert_array_equal(puma.gravload([0, 0, 0, 0, 0, 0]), puma.gravload(np.zeros(6)))


def test_non_finite_batches_name_the_first_entry(puma):
    # A batch tests its rows as it reads them; the error is still that of the first argument, in order, that
    # holds a NaN or an infinity, at its first such entry (flat index = row * 6 + column).
    rng = np.random.default_rng(3)
    q, qd, qdd = (rng.uniform(-1, 1, (1000, 6)) for _ in range(3))
    late = qd.copy()
    late[700, 4] = np.nan
    with pytest.raises(ValueError, match=r"^qd holds NaN \(flat index 4204\)$"):
        puma.rne(q, late, qdd)
    # q's NaN in a later row than qd's still comes first, as q is the first argument
    q2 = q.copy()
    q2[900, 0] = -np.inf
    with pytest.raises(ValueError, match=r"^q holds an infinity \(flat index 5400\)$"):
        puma.rne(q2, late, qdd)
    # a NaN comes before a later argument's wrong shape, and before rows that do not match
    with pytest.raises(ValueError, match=r"^q holds an infinity"):
        puma.rne(q2, np.zeros((1000, 5)), qdd)
    with pytest.raises(ValueError, match=r"^q holds an infinity"):
        puma.rne(q2, np.zeros((999, 6)), qdd)
    # a 1-D argument broadcast over the batch, and the last row of a batch longer than a block of rows
    with pytest.raises(ValueError, match=r"^tau holds NaN \(flat index 1\)$"):
        puma.fdyn(q, qd, np.array([0, np.nan, 0, 0, 0, 0]))
    last = qdd.copy()
    last[-1, -1] = np.nan
    with pytest.raises(ValueError, match=r"^qdd holds NaN \(flat index 5999\)$"):
        puma.rne(q, qd, last)


def test_batch_finiteness_test_at_the_edges_of_the_range(puma):
    # The batch's test looks at the exponent bits only: the largest finite doubles, subnormals and -0 pass;
    # every NaN (either sign, quiet or signalling, any payload) and both infinities are caught where they are.
    rng = np.random.default_rng(4)
    q, qd, qdd = (rng.uniform(-1, 1, (100, 6)) for _ in range(3))
    edge = qdd.copy()
    edge[10] = [np.finfo(float).max, -np.finfo(float).max, 5e-324, -5e-324, -0.0, np.finfo(float).tiny]
    assert puma.rne(q, qd, edge).shape == (100, 6)
    for bits, what in [(0x7FF8000000000000, "NaN"), (0xFFF8000000000000, "NaN"), (0x7FF0000000000001, "NaN"),
                       (0xFFFFFFFFFFFFFFFF, "NaN"), (0x7FF0000000000000, "an infinity"),
                       (0xFFF0000000000000, "an infinity")]:
        bad = qd.copy()
        bad.view(np.uint64)[70, 3] = bits
        with pytest.raises(ValueError, match=r"^qd holds %s \(flat index 423\)$" % what):
            puma.rne(q, bad, qdd)
