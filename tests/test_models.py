"""The models of the exam (robotics1.models), checked by independent routes."""

import dataclasses
import math
import re

import mpmath
import numpy as np
import pytest
import sympy as sp
from scipy.spatial.transform import Rotation

from robotics1.exam import exam_targets, exam_values
from robotics1.models import gear_train, ppr_robot, rolling_cylinder, rppr_robot
from robotics1.results import InverseSolution
from robotics1.rotations import axis_angle_from_rotation, euler_from_rotation, rot_z


# ------------------------------------------------------------- rolling cylinder
def test_cylinder_pose_against_scipy_and_the_exam():
    rng = np.random.default_rng(12)
    for _ in range(200):
        h, r = rng.uniform(0.05, 2.0, size=2)
        d, th, ph = rng.uniform(-3, 3), rng.uniform(-np.pi, np.pi), rng.uniform(-np.pi, np.pi)
        T = rolling_cylinder.cylinder_pose(h, r, d, th, ph)
        R0 = np.array([[0.0, 0, 1], [1, 0, 0], [0, 1, 0]])
        R_scipy = (Rotation.from_euler("z", th) * Rotation.from_matrix(R0)
                   * Rotation.from_euler("z", -d / r + ph)).as_matrix()
        np.testing.assert_allclose(T[:3, :3], R_scipy, atol=1e-12)
        np.testing.assert_allclose(T[:3, 3], Rotation.from_euler("z", th).apply([h / 2, d, r]), atol=1e-12)
    printed = [[0.5632, 0.6579, 0.5000, -1.1740], [-0.3251, -0.3798, 0.8660, 0.9665],
               [0.7597, -0.6503, 0, 0.1000], [0, 0, 0, 1]]
    data = exam_values("ex2")                                   # the exam's data, exact
    np.testing.assert_allclose(rolling_cylinder.cylinder_pose(**{k: float(v) for k, v in data.items()}), printed,
                               atol=5e-5)
    exact = rolling_cylinder.cylinder_pose(**data)
    assert exact[2, 3] == sp.Rational(1, 10) and not exact.atoms(sp.Float)


def test_rolling_keeps_the_axis_height_and_the_contact_point_still():
    d, r = sp.symbols("d r", positive=True)
    T = rolling_cylinder.initial_pose(sp.Symbol("h"), r) @ rolling_cylinder.rolling(d, r)
    assert sp.simplify(T[2, 3] - r) == 0
    contact = T[:3, :3].T @ sp.Matrix([0, 0, -r])             # in the body, touching now
    velocity = sp.diff(T, d) @ sp.Matrix.vstack(contact, sp.Matrix([1]))
    assert sp.simplify(velocity) == sp.zeros(4, 1)


@pytest.mark.parametrize("bad", [0, -0.1])
def test_cylinder_refuses_a_non_positive_size(bad):
    with pytest.raises(ValueError, match="Expected r to be positive"):
        rolling_cylinder.initial_pose(0.5, bad)


# -------------------------------------------------------------------- PPR robot
def test_ppr_tool_point_is_the_printed_formula():
    chain = ppr_robot.dh_chain(0.5)
    rng = np.random.default_rng(5)
    for q1, q2, q3 in rng.uniform(-2, 2, size=(200, 3)):
        p = chain.fk((q1, q2, q3))[:3, 3]
        np.testing.assert_allclose(p, [q2 - 0.5 * math.sin(q3), q1 + 0.5 * math.cos(q3), 0.0], atol=1e-12)
        u, v, phi = ppr_robot.to_workspace((q1, q2, q3))
        np.testing.assert_allclose(p[:2], [u + 0.5 * math.cos(phi), v + 0.5 * math.sin(phi)], atol=1e-12)
        np.testing.assert_allclose(ppr_robot.from_workspace((u, v, phi)), (q1, q2, q3), atol=1e-15)


def test_ppr_workspace_boundary_is_reached_within_the_joint_ranges():
    d = exam_values("ex3")                                       # the book's numeric example, exact
    ex = {"L": d["L"], "q1_range": (d["q1_min"], d["q1_max"]), "q2_range": (d["q2_min"], d["q2_max"]),
          "q3_range": (d["q3_min"], d["q3_max"])}
    W = ppr_robot.workspace(ex["L"], ex["q1_range"], ex["q2_range"], ex["q3_range"]).evalf()
    ranges = [tuple(map(float, r)) for r in ppr_robot.joint_ranges(ex["q1_range"], ex["q2_range"], ex["q3_range"])]
    chain = ppr_robot.dh_chain(float(ex["L"]))
    B = W.resample(200)
    Q = ppr_robot.from_workspace(W.preimage(B))
    assert Q.shape == (200, 3)
    for q, b in zip(Q, B):
        assert all(lo - 1e-12 <= x <= hi + 1e-12 for x, (lo, hi) in zip(q, ranges))
        np.testing.assert_allclose(chain.fk(q)[:2, 3], b, atol=1e-12)
    assert ranges[2] == (-3 * math.pi / 4, 0.0)
    with pytest.raises(ValueError, match="Expected \\(u, v, phi\\) rows of shape"):
        ppr_robot.from_workspace(np.zeros((2, 2)))
    with pytest.raises(ValueError, match="Expected q1_range to be \\(low, high\\) with low <= high"):
        ppr_robot.joint_ranges((2, 1), (0, 1), (0, 1))


# ------------------------------------------------------------------- gear train
def test_gear_train_answers_by_hand():
    data = exam_values("ex4")
    a = gear_train.answers(**data)
    n = sp.Integer(10) / sp.Rational(1, 2)                  # link over motor radius
    assert (a["n_me"], a["n_el"], a["n"]) == (80, sp.Rational(1, 4), n)
    assert a["J_l"] == sp.Rational(71, 100000) * n**2
    assert a["ddtheta_l"] == 10 / (2 * n * sp.Rational(71, 100000))
    assert (a["N"], a["N_e"]) == (144000, 36000)
    assert a["dtheta_m_turns"] == -80 * sp.Rational(100, 144000)
    floats = gear_train.answers(**{k: float(v) for k, v in data.items()})
    for key, value in a.items():
        assert floats[key] == pytest.approx(float(value), rel=1e-12), key
        assert not isinstance(floats[key], sp.Basic), key


# ------------------------------------------------------- one result vocabulary
def test_every_inverse_problem_speaks_the_same_vocabulary():
    results = [euler_from_rotation(rot_z(0.3), "ZXZ"), euler_from_rotation(rot_z(0.3), "ZYX"),
               axis_angle_from_rotation(np.eye(3)), axis_angle_from_rotation(rot_z(0.3)),
               rppr_robot.inverse_kinematics((0, 0, 3, math.pi / 2), 1.5),
               rppr_robot.inverse_kinematics((2, 2, 4, -math.pi / 4), 1.5),
               rppr_robot.inverse_kinematics((1, 1, 2, 0), 1.5)]
    for res in results:
        assert isinstance(res, InverseSolution)
        assert res.kind in type(res).KINDS and res.reason and isinstance(res.measure, float)
        assert isinstance(res.solutions, tuple) and all(isinstance(s, tuple) for s in res.solutions)
        assert isinstance(res.fixed, tuple) and str(res) == f"{res.describe()}  [{res.reason}]"
        with pytest.raises(dataclasses.FrozenInstanceError):
            res.kind = "none"
        hash(res)                                           # immutable all the way down
        if res.free:
            member = res.family((0.0, 0.6, 0.8) if res.free == ("r",) else 0.25)
            assert isinstance(member, tuple)
        else:
            with pytest.raises(ValueError, match="Expected a result with a free parameter"):
                res.family(0.25)
    assert [r.is_singular for r in results] == [True, False, True, False, True, False, False]


# ------------------------------------------- RPPR: q3 near the singular cylinder
@pytest.mark.parametrize("margin", [10.0 ** -k for k in range(3, 13)])
@pytest.mark.parametrize("L, alpha, direction", [(1.5, 0.0, (1, 0)), (1.5, math.pi, (0, -1)), (0.75, 0.0, (-1, 0))])
def test_q3_keeps_full_precision_near_the_singular_cylinder(margin, L, alpha, direction):
    """q3 = sqrt(rho^2 - c^2) from the float data taken as exact (mpmath at 50
    digits): at margin m the subtraction rho^2 - c^2 alone would lose
    log10(rho / m) digits; from the margin it keeps them."""
    c = abs(L * math.cos(alpha))                           # exact here: cos(0) = 1, cos(pi) = -1
    rho = c + margin
    px, py = rho * direction[0], rho * direction[1]
    res = rppr_robot.inverse_kinematics((px, py, 1.0, alpha), L, tol=0.0)   # below the default tol too
    assert res.kind == "regular"
    mpmath.mp.dps = 50
    exact = mpmath.sqrt(mpmath.mpf(px) ** 2 + mpmath.mpf(py) ** 2 - mpmath.mpf(c) ** 2)
    q3 = res.solutions[0][2]
    assert abs(mpmath.mpf(q3) - exact) / exact < 4e-16, (margin, q3, exact)
    assert res.measure == pytest.approx(margin, rel=1e-3)


# ------------------------------------------------------------ the exam's data
def test_the_exam_data_are_the_exams():
    """The data file (the one copy) against the exam's text, read by eye: the values the
    official solution uses."""
    R = sp.Rational
    assert exam_values("ex2") == {"h": R(1, 2), "r": R(1, 10), "d": R(3, 2), "vartheta": sp.pi / 3,
                                  "varphi": -sp.pi / 2}
    assert exam_values("ex4") == {"r_m": R(1, 2), "r_e": 40, "r_l": 10, "J_m": R(71, 100000), "tau_m": 10,
                                  "link_resolution_deg": R(1, 100), "pulse_rate": 100}
    assert gear_train.GEAR_NAMES == ("motor gear", "middle gear", "link gear")
    assert gear_train.gear_train(R(1, 2), 40, 10).names == gear_train.GEAR_NAMES
    assert gear_train.gear_train(R(1, 2), 40, 10).radii == (R(1, 2), 40, 10)
    ex3 = exam_values("ex3")
    assert (ex3["q3_min"], ex3["q3_max"]) == (-3 * sp.pi / 4, 0)
    assert [ex3[k] for k in ("L", "q1_min", "q1_max", "q2_min", "q2_max")] == [R(1, 2), R(1, 2), 2, R(1, 2), R(5, 2)]
    assert exam_values("ex5", "r_d1")["L"] == R(3, 2)
    assert exam_targets() == {"r_d1": (2, 2, 4, -sp.pi / 4), "r_d2": (0, 0, 3, sp.pi / 2), "r_d3": (1, 1, 2, 0),
                              "r_d4": (0, R(3, 2), 4, 0)}


def test_default_cylinder_pose_is_the_printed_one_exactly():
    T = rolling_cylinder.cylinder_pose(**exam_values("ex2"))
    a = -sp.Rational(3, 2) / sp.Rational(1, 10) - sp.pi / 2        # alpha + varphi
    th = sp.pi / 3
    expected = sp.Matrix([[-sp.sin(th) * sp.cos(a), sp.sin(th) * sp.sin(a), sp.cos(th),
                           sp.Rational(1, 4) * sp.cos(th) - sp.Rational(3, 2) * sp.sin(th)],
                          [sp.cos(th) * sp.cos(a), -sp.cos(th) * sp.sin(a), sp.sin(th),
                           sp.Rational(1, 4) * sp.sin(th) + sp.Rational(3, 2) * sp.cos(th)],
                          [sp.sin(a), sp.cos(a), 0, sp.Rational(1, 10)], [0, 0, 0, 1]])
    assert sp.simplify(T - expected) == sp.zeros(4, 4)
    assert rolling_cylinder.initial_pose(sp.Rational(1, 2), sp.Rational(1, 10)) == sp.Matrix([[0, 0, 1, sp.Rational(1, 4)], [1, 0, 0, 0],
                                                         [0, 1, 0, sp.Rational(1, 10)], [0, 0, 0, 1]])
    assert sp.simplify(rolling_cylinder.rolling(sp.Rational(3, 2), sp.Rational(1, 10)) - sp.Matrix([[sp.cos(15), sp.sin(15), 0, sp.Rational(3, 2)],
                                                               [-sp.sin(15), sp.cos(15), 0, 0],
                                                               [0, 0, 1, 0], [0, 0, 0, 1]])) == sp.zeros(4, 4)


def test_ppr_chain_is_table_2_with_the_printed_base_and_tool():
    L = sp.Symbol("L", positive=True)
    q1, q2, q3 = sp.symbols("q1:4", real=True)
    chain = ppr_robot.dh_chain(L)
    assert chain.table() == sp.Matrix([[-sp.pi / 2, 0, q1, 0], [-sp.pi / 2, 0, q2, -sp.pi / 2], [0, L, 0, q3]])
    assert chain.joints == ("prismatic", "prismatic", "revolute")
    assert chain.base == sp.Matrix([[0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 0], [0, 0, 0, 1]])
    assert chain.tool == sp.Matrix([[0, 0, 1, 0], [0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 0, 1]])
    p = sp.simplify(chain.fk((q1, q2, q3))[:3, 3])
    assert sp.simplify(p - sp.Matrix([q2 - L * sp.sin(q3), q1 + L * sp.cos(q3), 0])) == sp.zeros(3, 1)
    assert ppr_robot.phi_range((-3 * sp.pi / 4, 0)) == (-sp.pi / 4, sp.pi / 2)
    assert ppr_robot.to_workspace((q1, q2, q3)) == (q2, q1, q3 + sp.pi / 2)
    assert ppr_robot.from_workspace((q2, q1, q3 + sp.pi / 2)) == (q1, q2, q3)
    q3_range = (-3 * math.pi / 4, 0.0)
    W = ppr_robot.workspace(0.5, (0.5, 2.0), (0.5, 2.5), q3_range)
    assert W.x_range == (0.5, 2.5) and W.y_range == (0.5, 2.0)          # u = q2, v = q1
    with pytest.raises(ValueError, match="Expected the x range to be longer"):
        ppr_robot.workspace(0.5, (0.5, 2.0), (0.5, 1.0), q3_range)
    ppr_robot.workspace(0.5, (0.5, 2.0), (0.5, 1.0), q3_range, check_size=False)


def test_ppr_from_workspace_rows_are_floats_and_checked():
    """Rows of (u, v, phi) come back as a float array, sympy numbers evaluated
    (pi - pi/2 = pi/2 by hand); a bad entry is named by row and column."""
    Q = ppr_robot.from_workspace(np.array([[1, 2, sp.pi], [0.5, -1, 0]], dtype=object))
    assert Q.dtype == np.float64 and ppr_robot.from_workspace(np.zeros((0, 3))).shape == (0, 3)
    np.testing.assert_allclose(Q, [[2.0, 1.0, math.pi / 2], [-1.0, 0.5, -math.pi / 2]], rtol=0, atol=1e-15)
    with pytest.raises(ValueError, match=r"^Expected w\[0\]\[1\] to be a finite real number, got nan\.$"):
        ppr_robot.from_workspace(np.array([[0.0, float("nan"), 0.0]]))
    with pytest.raises(ValueError, match=r"^Expected w\[1\]\[0\] to be a number \(not a free symbol\), got x\.$"):
        ppr_robot.from_workspace(np.array([[0, 0, 0], [sp.Symbol("x"), 0, 0]], dtype=object))


def test_cylinder_pose_refuses_a_centre_beyond_the_floats():
    """A pose whose centre overflows names d, and says what overflowed with the data."""
    with np.errstate(over="ignore", invalid="ignore"):
        with pytest.raises(ValueError, match=re.escape(
                "Expected d such that the centre's position (h/2, d, r) turned by vartheta "
                "(h = 1.79e+308, r = 1e+300) is finite, got 1.79e+308.")):
            rolling_cylinder.cylinder_pose(1.79e308, 1e300, 1.79e308, math.pi / 4, 0.0)
