"""robotics1.exam's answers: the exam's data give the official solution's numbers.

The exam's data (the package's exam/data/midterm-2024-11-22.toml) must give
the official solution's numbers; other data are checked by independent routes
(scipy's Rotation, forward kinematics written out, arc lengths of the gears);
the values are parsed exactly and safely, and a bad one names its datum. The
command line that prints these answers: tests/test_cli.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from scipy.spatial.transform import Rotation

from robotics1 import exam
from robotics1.checks import assert_printed


def num(x) -> str:
    """A float as the command line would get it."""
    return repr(float(x))


# ------------------------------------------------------------------ the exam's data
def test_data_file_has_every_key():
    data = exam.load_data()
    for ex, keys in exam.KEYS.items():
        table = dict(data[ex])
        if ex == "ex5":
            assert set(table.pop("targets")) == {"r_d1", "r_d2", "r_d3", "r_d4"}
            keys = ("L",)
        assert set(table) == set(keys), ex


def test_exam_ex1_official():
    a = exam.solve("ex1", exam.exam_data("ex1"))
    assert_printed(a["R_i"], [[0.5, -0.7071, 0.5], [0.7071, 0, -0.7071], [0.5, 0.7071, 0.5]], 4, "R_i")
    assert_printed(a["R_f"], [[0.8660, -0.3536, -0.3536], [0.3536, 0.9330, -0.0670],
                              [0.3536, -0.0670, 0.9330]], 4, "R_f")
    assert_printed(a["R_if"], [[0.8598, 0.4495, 0.2424], [-0.3624, 0.2026, 0.9097],
                               [0.3598, -0.8700, 0.3371]], 4, "R_if")
    assert a["kind"] == "regular"
    assert_printed(a["sigma"], 0.9793, 4, "sigma")
    assert_printed(a["solutions"], [[-2.7625, 1.3668, 2.6647], [0.3791, -1.3668, -0.4769]], 4, "solutions")


def test_exam_ex2_official():
    a = exam.solve("ex2", exam.exam_data("ex2"))
    assert_printed(a["wTc"], [[0.5632, 0.6579, 0.5, -1.1740], [-0.3251, -0.3798, 0.8660, 0.9665],
                              [0.7597, -0.6503, 0, 0.1], [0, 0, 0, 1]], 4, "wTc")


def test_exam_ex3_book_example():
    a = exam.solve("ex3", exam.exam_data("ex3"))
    s = 0.5 / math.sqrt(2)
    want = [(0.5, 1.0), (0.5 + s, 0.5 + s), (0.5 + s, 0.5 - s), (2.5 + s, 0.5 - s), (3.0, 0.5),
            (3.0, 2.0), (2.5, 2.5), (0.5, 2.5)]
    np.testing.assert_allclose(a["vertices"], want, atol=1e-12)
    assert a["pieces"] == ["arc", "segment", "segment", "arc", "segment", "arc", "segment", "segment"]
    # the chapter's closed form: D1 D2 + L (D1 + (1 + sqrt2/2) D2) + L^2 (pi/4 - 1/2)
    D1, D2, L = 1.5, 2.0, 0.5
    area = D1 * D2 + L * (D1 + (1 + math.sqrt(2) / 2) * D2) + L ** 2 * (math.pi / 4 - 0.5)
    assert math.isclose(a["area"], area, rel_tol=1e-12)


def test_exam_ex4_official():
    a = exam.solve("ex4", exam.exam_data("ex4"))
    for key, printed, decimals in [("n_me", 80, 0), ("n_el", 0.25, 2), ("n", 20, 0), ("J_l", 0.284, 3),
                                   ("ddtheta_l", 352, 0), ("N", 144000, 0), ("N_e", 36000, 0),
                                   ("dtheta_m_turns", -0.056, 3), ("dtheta_m_rad", -0.349, 3)]:
        assert_printed(a[key], printed, decimals, key)
    assert isinstance(a["N"], int) and isinstance(a["N_e"], int)


@pytest.mark.parametrize("target, kind, printed", [
    ("r_d1", "regular", [[1.9718, 5.0607, 2.6220, -0.7854], [-0.4010, 5.0607, -2.6220, -0.7854]]),
    ("r_d2", "singular-infinite", []),
    ("r_d3", "none", []),
    ("r_d4", "singular-single", [[1.5708, 4, 0, 0]]),
])
def test_exam_ex5_official(target, kind, printed):
    a = exam.solve("ex5", exam.exam_data("ex5", target))
    assert a["kind"] == kind
    if printed:
        assert_printed(a["solutions"], printed, 4, target)
    else:
        assert a["solutions"] == []
    if kind == "singular-infinite":
        assert_printed([a["fixed"][k] for k in ("q2", "q3", "q4")], [1.5, 0, 1.5708], 4, "fixed")
    else:
        assert a["fixed"] == {}


# ------------------------------------------------------------------ other data, independent routes
def test_ex1_other_data_against_scipy():
    rng = np.random.default_rng(13)
    for _ in range(50):
        ang = rng.uniform(-np.pi, np.pi, 3)
        axis = rng.normal(size=3) * 3
        theta = rng.uniform(0, np.pi)
        a = exam.solve("ex1", {"alpha": num(ang[0]), "beta": num(ang[1]), "gamma": num(ang[2]),
                               "axis": ",".join(map(num, axis)), "theta": num(theta)})
        R_i = Rotation.from_euler("ZXY", ang).as_matrix()             # intrinsic = moving axes
        R_f = Rotation.from_rotvec(axis / np.linalg.norm(axis) * theta).as_matrix()
        np.testing.assert_allclose(a["R_i"], R_i, atol=1e-12)
        np.testing.assert_allclose(a["R_f"], R_f, atol=1e-12)
        np.testing.assert_allclose(a["R_if"], R_i.T @ R_f, atol=1e-12)
        assert a["kind"] == "regular" and len(a["solutions"]) == 2
        for triple in a["solutions"]:                                   # extrinsic yxy = fixed axes
            np.testing.assert_allclose(Rotation.from_euler("yxy", triple).as_matrix(), R_i.T @ R_f, atol=1e-10)


def test_ex1_singular_and_theta_pi():
    a = exam.solve("ex1", {"alpha": "0", "beta": "0", "gamma": "pi/5", "axis": "0, 2, 0", "theta": "pi/2"})
    assert a["kind"] == "singular" and a["solutions"] == []
    assert a["fixed"] == pytest.approx({"chi": 0.0, "phi + psi": math.pi / 2 - math.pi / 5})
    b = exam.solve("ex1", {"alpha": "pi/3", "beta": "0", "gamma": "0", "axis": "1, 1, 0", "theta": "pi"})
    R_f = Rotation.from_rotvec(np.array([1, 1, 0]) / math.sqrt(2) * math.pi).as_matrix()
    np.testing.assert_allclose(b["R_f"], R_f, atol=1e-12)
    assert b["axis_unit"] == pytest.approx([math.sqrt(0.5), math.sqrt(0.5), 0])


def test_ex2_other_data_by_elementary_motions():
    """Independent route: the centre ends at Rz(vartheta) (h/2, d, r); z_c = Rz(vartheta) x_w;
    the body turned by varphi - d/r about z_c (scipy builds the rotations)."""
    for h, r, d, th, ph in [(0.5, 0.1, 1.5, math.pi / 3, -math.pi / 2), (2.0, 0.3, 0.7, -2.0, 0.4),
                            (0.1, 1.0, 6.0, math.pi, math.pi)]:
        a = exam.solve("ex2", dict(h=repr(h), r=repr(r), d=repr(d), vartheta=repr(th), varphi=repr(ph)))
        T = np.array(a["wTc"])
        Rz = Rotation.from_euler("z", th).as_matrix()
        np.testing.assert_allclose(T[:3, 3], Rz @ [h / 2, d, r], atol=1e-12)
        R_in = np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0]])
        R = Rz @ R_in @ Rotation.from_euler("z", ph - d / r).as_matrix()
        np.testing.assert_allclose(T[:3, :3], R, atol=1e-12)
        np.testing.assert_allclose(T[3], [0, 0, 0, 1])


def test_ex3_other_data_by_sampling():
    """Every sampled configuration's tip is inside; every vertex is reached by some joint values in range."""
    rng = np.random.default_rng(3)
    for L, q1, q2, q3 in [(1.0, (0, 3), (-1, 2.5), (-math.pi / 2, math.pi / 4)),
                          (0.3, (1, 2), (0, 0.7), (0, math.pi))]:
        data = dict(L=repr(L), q1_min=repr(q1[0]), q1_max=repr(q1[1]), q2_min=repr(q2[0]), q2_max=repr(q2[1]),
                    q3_min=repr(q3[0]), q3_max=repr(q3[1]))
        sol = exam.solution("ex3", data)
        a, W = sol.answers, sol.result
        Q = np.column_stack([rng.uniform(*q1, 4000), rng.uniform(*q2, 4000), rng.uniform(*q3, 4000)])
        tips = np.column_stack([Q[:, 1] - L * np.sin(Q[:, 2]), Q[:, 0] + L * np.cos(Q[:, 2])])
        assert W.contains(tips).all()
        t = np.linspace(*q3, 20001)
        for x, y in a["vertices"]:
            u, v = x + L * np.sin(t), y - L * np.cos(t)        # (q2, q1) for each q3
            tol = 1e-7                                        # the grid's step in q3 is 1e-4
            ok = (u >= q2[0] - tol) & (u <= q2[1] + tol) & (v >= q1[0] - tol) & (v <= q1[1] + tol)
            assert ok.any(), (x, y)


def test_ex4_other_data_by_arc_lengths():
    """Meshing gears share their pitch-circle arc length and reverse the sense: from that alone."""
    for r_m, r_e, r_l, J_m, tau, res, rate in [(0.5, 40, 10, 7.1e-4, 10, 0.01, 100),
                                               (1.5, 12, 30, 2e-4, 0.8, 0.05, 1200)]:
        a = exam.solve("ex4", dict(r_m=repr(r_m), r_e=repr(r_e), r_l=repr(r_l), J_m=repr(J_m), tau_m=repr(tau),
                                   link_resolution_deg=repr(res), pulse_rate=repr(rate)))
        theta_m = 1.0
        theta_e = -r_m * theta_m / r_e
        theta_l = -r_e * theta_e / r_l
        n = theta_m / theta_l
        assert a["n"] == pytest.approx(n) and a["n_me"] == pytest.approx(-theta_m / theta_e)
        assert a["n_el"] == pytest.approx(-theta_e / theta_l)
        # the matched inertia maximises the link acceleration tau / (J_m n' + J_l / n') at n' = n
        grid = np.linspace(0.5 * n, 1.5 * n, 20001)
        acc = tau / (J_m * grid + a["J_l"] / grid)
        assert grid[np.argmax(acc)] == pytest.approx(n, rel=1e-3)
        assert a["ddtheta_l"] == pytest.approx(acc.max(), rel=1e-9)
        # N counts per encoder turn resolve res on the link, N - 1 do not
        link_step = lambda N: 360 / N * abs(theta_l / theta_e)   # noqa: E731
        assert link_step(a["N"]) <= res * (1 + 1e-12) and link_step(a["N"] - 1) > res
        assert 4 * a["N_e"] >= a["N"] > 4 * (a["N_e"] - 1)
        assert a["dtheta_m_turns"] == pytest.approx(rate / a["N"] * theta_m / theta_e)
        assert a["dtheta_m_rad"] == pytest.approx(2 * math.pi * a["dtheta_m_turns"])


# The task vector from Table 1, the four DH matrices multiplied out by hand: the one written-out
# route, kept in robotics1.variants (which checks every variant with it).
from robotics1.exam.ex5 import fk_rppr  # noqa: E402


def test_ex5_other_data_by_forward_kinematics():
    from scipy.optimize import least_squares

    rng = np.random.default_rng(5)
    for _ in range(40):
        L = rng.uniform(0.5, 2)
        r_d = [*rng.uniform(-3, 3, 3), rng.uniform(-math.pi, math.pi)]
        a = exam.solve("ex5", dict(L=num(L), p_x=num(r_d[0]), p_y=num(r_d[1]), p_z=num(r_d[2]),
                                   alpha=num(r_d[3])))
        if a["kind"] == "regular":
            for q in a["solutions"]:
                np.testing.assert_allclose(fk_rppr(q, L), r_d, atol=1e-10)
        else:
            assert a["kind"] == "none"
            fit = least_squares(lambda q: fk_rppr(q, L) - r_d, x0=[0.1, 0.1, 0.1, r_d[3]])
            assert np.linalg.norm(fit.fun) > 1e-4           # no configuration reaches it
    a = exam.solve("ex5", dict(L="2", p_x="sqrt(2)", p_y="-sqrt(2)", p_z="1", alpha="0"))
    assert a["kind"] == "singular-single"
    np.testing.assert_allclose(fk_rppr(a["solutions"][0], 2), [math.sqrt(2), -math.sqrt(2), 1, 0], atol=1e-9)
    a = exam.solve("ex5", dict(L="2", p_x="0", p_y="0", p_z="1", alpha="-pi/2"))
    assert a["kind"] == "singular-infinite" and a["fixed"] == pytest.approx({"q2": 3, "q3": 0, "q4": -math.pi / 2})
    for q1 in np.linspace(-3, 3, 7):
        np.testing.assert_allclose(fk_rppr([q1, 3, 0, -math.pi / 2], 2), [0, 0, 1, -math.pi / 2], atol=1e-9)


# ------------------------------------------------------------------ parsing
@pytest.mark.parametrize("text, value", [("pi/6", sp.pi / 6), ("-3*pi/4", -3 * sp.pi / 4),
                                         ("7.1e-4", sp.Rational(71, 100000)), ("sqrt(2)/2", sp.sqrt(2) / 2),
                                         ("2**-1", sp.Rational(1, 2)), (" 1.5 ", sp.Rational(3, 2)),
                                         ("cos(pi/3)", sp.Rational(1, 2)), ("1_000", 1000)])
def test_parse_value_exact(text, value):
    assert sp.simplify(exam.parse_value(text) - value) == 0


@pytest.mark.parametrize("text, why", [("__import__('os').system('x')", "call is not allowed"),
                                       ("x + 1", "unknown name x"), ("().__class__", "attribute"),
                                       ("1/0", "finite"), ("sqrt(-1)", "real"), ("'a'", "not a number"),
                                       ("1 +", "not an expression"), ("9**99", "exponent"), ("", "empty"),
                                       ("[1, 2]", "list")])
def test_parse_value_rejects(text, why):
    with pytest.raises(exam.DataError, match=r"^alpha: ") as err:
        exam.parse_value(text, "alpha")
    assert why in str(err.value)
