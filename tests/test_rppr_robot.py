"""Tests of robotics1.models.rppr_robot: the RPPR robot of Exercise 5."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from robotics1.models import rppr_robot as rppr
from robotics1.models.rppr_robot import (branch, in_secondary_workspace, in_ws1, inverse_kinematics, jacobian,
                            jacobian_determinant, reachable_alpha, task_vector, ws1_radius)

L_EXAM = 1.5
q1, q2, q3, q4 = Q = sp.symbols("q1:5", real=True)
Ls = sp.Symbol("L", positive=True)


def fk_error(q, r_d, L):
    """Largest component error of r(q) against r_d (angles compared modulo 2 pi)."""
    r = task_vector(q, L)
    d = np.asarray(r, float) - np.asarray(r_d, float)
    d[3] = math.remainder(d[3], 2 * math.pi)
    return float(np.max(np.abs(d)))


# ----------------------------------------------------------------- the model
def test_task_vector_symbolic_is_eq_1():
    r = task_vector(Q, Ls)
    printed = sp.Matrix([sp.sin(q1) * q3 + Ls * sp.cos(q1) * sp.cos(q4),
                         -sp.cos(q1) * q3 + Ls * sp.sin(q1) * sp.cos(q4),
                         q2 + Ls * sp.sin(q4), q4])
    assert sp.simplify(r - printed) == sp.zeros(4, 1)


def test_task_vector_numeric_matches_symbolic():
    rng = np.random.default_rng(0)
    r_sym = sp.lambdify((Q, Ls), task_vector(Q, Ls), "numpy")
    for _ in range(50):
        q = rng.uniform(-3, 3, 4)
        L = rng.uniform(0.1, 3)
        np.testing.assert_allclose(task_vector(q, L), np.asarray(r_sym(q, L), float).ravel(), atol=1e-12)


def test_dh_chain_symbolic_0T4_is_the_solution_matrix():
    T = rppr.dh_chain(Ls).fk(Q)
    c1, s1, c4, s4 = sp.cos(q1), sp.sin(q1), sp.cos(q4), sp.sin(q4)
    printed = sp.Matrix([
        [c1 * c4, -c1 * s4, s1, s1 * q3 + Ls * c1 * c4],
        [s1 * c4, -s1 * s4, -c1, -c1 * q3 + Ls * s1 * c4],
        [s4, c4, 0, q2 + Ls * s4],
        [0, 0, 0, 1]])
    assert sp.simplify(T - printed) == sp.zeros(4, 4)


def test_task_vector_is_origin_of_RF4_plus_q4_numerically():
    rng = np.random.default_rng(1)
    chain = rppr.dh_chain(L_EXAM)
    for _ in range(200):
        q = rng.uniform(-4, 4, 4)
        T = chain.fk(q)
        np.testing.assert_allclose(task_vector(q, L_EXAM), np.r_[T[:3, 3], q[3]], atol=1e-12)


# ------------------------------------------------------------ the exam cases
def test_exam_case_1_regular():
    res = inverse_kinematics([2, 2, 4, -np.pi / 4], L_EXAM)
    assert res.kind == "regular" and not res.is_singular
    np.testing.assert_allclose(res.q_plus, [1.9718, 5.0607, 2.6220, -0.7854], atol=5e-5)
    np.testing.assert_allclose(res.q_minus, [-0.4010, 5.0607, -2.6220, -0.7854], atol=5e-5)
    for q in res.solutions:
        assert fk_error(q, res.r_d, L_EXAM) < 1e-12


def test_exam_case_2_singular_infinite():
    res = inverse_kinematics([0, 0, 3, np.pi / 2], L_EXAM)
    assert res.kind == "singular-infinite" and res.is_singular
    assert res.free == ("q1",) and res.solutions == ()
    np.testing.assert_allclose([dict(res.fixed)[k] for k in ("q2", "q3", "q4")], [1.5, 0, 1.5708], atol=5e-5)
    for a in np.linspace(-np.pi, np.pi, 13):
        assert fk_error(res.family(a), res.r_d, L_EXAM) < 1e-12


def test_exam_case_3_none():
    res = inverse_kinematics([1, 1, 2, 0], L_EXAM)
    assert res.kind == "none" and res.solutions == () and res.fixed == ()
    assert "workspace" in res.reason and res.measure < 0


def test_exam_case_4_singular_single():
    res = inverse_kinematics([0, 1.5, 4, 0], L_EXAM)
    assert res.kind == "singular-single"
    assert len(res.solutions) == 1
    np.testing.assert_allclose(res.solutions[0], [1.5708, 4, 0, 0], atol=5e-5)
    assert fk_error(res.solutions[0], res.r_d, L_EXAM) < 1e-12


def test_rounding_does_not_flip_the_class():
    # px^2 + py^2 - L^2 cos^2(pi/2) is -2e-32 in floats: still singular, not "none"
    assert L_EXAM**2 * math.cos(math.pi / 2) ** 2 > 0
    assert inverse_kinematics([0, 0, 3, math.pi / 2], L_EXAM).kind == "singular-infinite"
    assert inverse_kinematics([0, 0, 3, -math.pi / 2], L_EXAM).kind == "singular-infinite"
    # on the cylinder, computed through trigonometry, in every direction
    for t in np.linspace(-np.pi, np.pi, 37):
        for a in (0.0, 0.4, -1.1, 2.5):
            c = L_EXAM * abs(math.cos(a))
            res = inverse_kinematics([c * math.cos(t), c * math.sin(t), 1.0, a], L_EXAM)
            assert res.kind == "singular-single", (t, a, res)


def test_exact_sympy_inputs_are_accepted():
    res = inverse_kinematics([0, 0, 3, sp.pi / 2], sp.Rational(3, 2))
    assert res.kind == "singular-infinite"


# ------------------------------------------------------- random round trips
def _random_targets(rng, n, L):
    """Targets of every class, many of them within 1e-9 of a singularity."""
    out = []
    for k in range(n):
        alpha = rng.uniform(-np.pi, np.pi)
        R = L * abs(math.cos(alpha))
        t = rng.uniform(-np.pi, np.pi)
        pz = rng.uniform(-5, 5)
        kind = k % 6
        if kind == 0:      # regular, well outside
            rho = R + rng.uniform(0.01, 5)
        elif kind == 1:    # inside: none
            rho = R * rng.uniform(0, 0.999) if R > 1e-6 else None
        elif kind == 2:    # within 1e-9 of the singular cylinder, either side
            rho = max(R + rng.uniform(-1e-9, 1e-9), 0.0)
        elif kind == 3:    # just outside the tolerance band: regular, tiny q3
            rho = R + rng.uniform(2e-9, 1e-6)
        elif kind == 4:    # q1 undefined: on z0 with alpha within ~1e-10 of +-pi/2
            alpha = math.copysign(math.pi / 2, rng.uniform(-1, 1)) + rng.uniform(-5e-11, 5e-11)
            rho = rng.uniform(0, 5e-10)
        else:              # just inside the tolerance band: none
            rho = R - rng.uniform(2e-9, 1e-6) if R > 1e-6 else None
        if rho is None:
            continue
        out.append((rho * math.cos(t), rho * math.sin(t), pz, alpha))
    return out


@pytest.mark.parametrize("L", [L_EXAM, 0.2, 3.0])
def test_fk_of_every_solution_reproduces_the_target(L):
    rng = np.random.default_rng(2024 + int(10 * L))
    tol = 1e-9
    seen = dict.fromkeys(rppr.KINDS, 0)
    for r_d in _random_targets(rng, 3000, L):
        res = inverse_kinematics(r_d, L, tol=tol)
        seen[res.kind] += 1
        rho = math.hypot(r_d[0], r_d[1])
        m = rho - L * abs(math.cos(r_d[3]))
        assert math.isclose(res.measure, m, abs_tol=1e-15)
        if res.kind == "regular":
            assert m > tol and len(res.solutions) == 2
            qp, qm = res.q_plus, res.q_minus
            assert qp[2] > 0 > qm[2]
            for q in (qp, qm):
                assert np.all(np.isfinite(q))
                assert fk_error(q, r_d, L) < 1e-9 * max(1.0, rho)
        elif res.kind == "singular-single":
            assert abs(m) <= tol and rho + L * abs(math.cos(r_d[3])) > tol
            (q,) = res.solutions
            assert q[2] == 0.0 and np.all(np.isfinite(q))
            assert fk_error(q, r_d, L) <= tol + 1e-12
        elif res.kind == "singular-infinite":
            assert abs(m) <= tol and rho + L * abs(math.cos(r_d[3])) <= tol and res.free == ("q1",)
            for a in rng.uniform(-np.pi, np.pi, 3):
                assert fk_error(res.family(a), r_d, L) <= tol + 1e-12
        else:
            assert m < -tol and res.solutions == ()
    assert all(v > 100 for v in seen.values()), seen


@pytest.mark.parametrize("rho, dalpha", [(1e-9, 1e-9), (1e-9, -1e-9), (0.6e-9, 0.4e-9), (0.0, 0.6e-9),
                                         (0.9e-9, 0.0), (0.3e-9, -0.2e-9)])
def test_singular_targets_are_reproduced_within_tol(rho, dalpha):
    """The documented bound: FK of every returned solution (every q1 of a singular-infinite
    family) lands within tol of the target. rho ~ 1e-9 with alpha = pi/2 + 1e-9 used to be
    called singular-infinite although q1 = pi misses it by rho + L|cos(alpha)| = 2.5e-9."""
    tol = 1e-9
    for t in np.linspace(-np.pi, np.pi, 9):
        r_d = (rho * math.cos(t), rho * math.sin(t), 3.0, math.pi / 2 + dalpha)
        res = inverse_kinematics(r_d, L_EXAM, tol=tol)
        assert res.is_singular, res
        qs = ([res.family(a) for a in np.linspace(-np.pi, np.pi, 73)] if res.kind == "singular-infinite"
              else [np.array(q) for q in res.solutions])
        assert max(fk_error(q, r_d, L_EXAM) for q in qs) <= tol, res
    c = L_EXAM * abs(math.cos(math.pi / 2 + dalpha))
    assert res.kind == ("singular-infinite" if rho + c <= tol else "singular-single")


def test_q_plus_and_q_minus_are_the_two_branches():
    rng = np.random.default_rng(7)
    for _ in range(200):
        q = np.r_[rng.uniform(-np.pi, np.pi), rng.uniform(-3, 3), rng.uniform(0.05, 3), rng.uniform(-3, 3)]
        q[3] = math.remainder(q[3], 2 * math.pi)
        res = inverse_kinematics(task_vector(q, L_EXAM), L_EXAM)
        assert res.kind == "regular"
        np.testing.assert_allclose(res.q_plus, q, atol=1e-9)
        # the other solution: q3 -> -q3, same q2 and q4, another q1; it reaches the same target
        qm = res.q_minus
        assert math.isclose(qm[2], -q[2], abs_tol=1e-12) and np.allclose(qm[[1, 3]], q[[1, 3]], atol=1e-12)
        assert fk_error(qm, task_vector(q, L_EXAM), L_EXAM) < 1e-12


@pytest.mark.parametrize("r_d, L, match", [
    ([0, 0, 3, np.pi / 2], L_EXAM, "p_x\\^2 \\+ p_y\\^2 - L\\^2 cos\\^2\\(alpha\\) = -8.4"),   # r_d2: -2e-32 radicand
    ([0, 0, 3, sp.pi / 2], sp.Rational(3, 2), "atan2\\(0, 0\\)"),                            # exact r_d2
    ([1, 1, 2, 0], L_EXAM, "p_x\\^2 \\+ p_y\\^2 - L\\^2 cos\\^2\\(alpha\\) = -0.25 < 0"),   # r_d3, inside
    ([1, 1, 2, 0], sp.Rational(3, 2), "= -1/4 < 0"),
])
def test_branch_refuses_targets_where_it_has_no_value(r_d, L, match):
    for sign in (1, -1):
        with pytest.raises(ValueError, match=match) as err:
            branch(r_d, L, sign)
        assert "use inverse_kinematics" in str(err.value)


def test_branch_on_the_cylinder_and_regular_is_finite():
    q = branch([0, 1.5, 4, 0], L_EXAM, 1)                                   # r_d4: q3 = 0, q1 defined
    np.testing.assert_allclose(q, [math.pi / 2, 4, 0, 0], atol=1e-15)
    for r_d in ([2, 2, 4, -np.pi / 4], [2.5, -0.2, 1, 1.2], [0.1, 0.1, 3, 0.05 + np.pi / 2]):
        for sign in (1, -1):
            q = branch(r_d, L_EXAM, sign)
            assert np.all(np.isfinite(q)) and fk_error(q, r_d, L_EXAM) < 1e-12


def test_exact_inputs_stay_exact():
    """Integers and Rationals next to symbols stay exact (no 1.50000000000000)."""
    L = sp.Rational(3, 2)
    q = branch([2, 2, 4, -sp.pi / 4], L, +1)
    assert not q.has(sp.Float)
    assert q[1] == 4 + 3 * sp.sqrt(2) / 4 and q[2] == sp.sqrt(110) / 4
    q = branch([0, 3, 4, sp.Integer(0)], 3, +1)
    assert q == sp.Matrix([sp.pi / 2, 4, 0, 0]) and not q.has(sp.Float)
    r = task_vector([sp.pi / 2, 1, 2, 0], 2)
    assert r == sp.Matrix([2, 2, 1, 0]) and not r.has(sp.Float)
    J = jacobian([sp.Integer(0), 1, 0, 0], 2)
    assert not J.has(sp.Float) and J[1, 0] == 2 and J[2, 3] == 2
    assert isinstance(ws1_radius(sp.pi / 3, 2), sp.Integer) and ws1_radius(sp.pi / 3, 2) == 1
    assert isinstance(jacobian_determinant([q1, 1, 2, 0], 2), sp.Integer)
    # a float stays a float, as given
    assert task_vector(Q, 1.5).has(sp.Float) and isinstance(ws1_radius(0.3, 1.5), float)


def test_task_vector_and_jacobian_follow_the_dh_chain(monkeypatch):
    """r and J come from dh_chain (one definition): a changed table changes both."""
    from robotics1.dh import DHChain, DHLink

    def other_chain(L):   # the same robot with the last joint twisted: a different r(q)
        return DHChain([DHLink(0, 0, 0, 0, "R"), DHLink(sp.pi / 2, 0, 0, 0, "P"),
                        DHLink(0, 0, 0, 0, "P"), DHLink(sp.pi / 2, L, 0, 0, "R")])

    rppr._model.cache_clear()
    monkeypatch.setattr(rppr, "dh_chain", other_chain)
    try:
        T = other_chain(Ls).fk(Q)
        expected = sp.Matrix([*T[:3, 3], q4])
        assert sp.simplify(task_vector(Q, Ls) - expected) == sp.zeros(4, 1)
        assert sp.simplify(jacobian(Q, Ls) - expected.jacobian(sp.Matrix(Q))) == sp.zeros(4, 4)
        q = np.array([0.3, 1.0, -2.0, 0.5])
        np.testing.assert_allclose(task_vector(q, 1.5), np.r_[other_chain(1.5).fk(q)[:3, 3], q[3]], atol=1e-12)
    finally:
        rppr._model.cache_clear()


def test_branch_symbolic_solves_eq_1():
    px, py, pz, a = sp.symbols("p_x p_y p_z alpha", real=True)
    for s in (1, -1):
        q = branch([px, py, pz, a], Ls, s)
        assert q[3] == a and sp.simplify(q[1] - (pz - Ls * sp.sin(a))) == 0
        # check r(q) = r_d numerically at a regular sample point
        subs = {px: 2, py: 2, pz: 4, a: -sp.pi / 4, Ls: sp.Rational(3, 2)}
        r = task_vector(list(q.subs(subs)), sp.Rational(3, 2))
        assert np.allclose(np.array(r, dtype=float).ravel(), [2, 2, 4, -np.pi / 4], atol=1e-12)


# ---------------------------------------------------------- Jacobian
def test_jacobian_is_the_derivative_of_r():
    J = jacobian(Q, Ls)
    assert sp.simplify(J - task_vector(Q, Ls).jacobian(sp.Matrix(Q))) == sp.zeros(4, 4)


def test_jacobian_determinant_is_q3():
    assert sp.simplify(jacobian_determinant(Q, Ls) - q3) == 0
    assert sp.simplify(jacobian_determinant(Q, Ls) - jacobian(Q, Ls).det()) == 0
    rng = np.random.default_rng(3)
    for _ in range(100):
        q = rng.uniform(-3, 3, 4)
        J = jacobian(q, L_EXAM)
        assert math.isclose(jacobian_determinant(q, L_EXAM), np.linalg.det(J), abs_tol=1e-12)
        assert math.isclose(np.linalg.det(J), q[2], abs_tol=1e-12)


def test_jacobian_numeric_against_finite_differences():
    rng = np.random.default_rng(4)
    h = 1e-6
    for _ in range(20):
        q = rng.uniform(-3, 3, 4)
        J = jacobian(q, L_EXAM)
        Jfd = np.column_stack([(task_vector(q + h * e, L_EXAM) - task_vector(q - h * e, L_EXAM)) / (2 * h)
                               for e in np.eye(4)])
        np.testing.assert_allclose(J, Jfd, atol=1e-8)


# ---------------------------------------------------------- workspace
def test_workspace():
    assert ws1_radius(0.0, L_EXAM) == 1.5
    assert sp.simplify(ws1_radius(sp.Symbol("alpha", real=True), Ls) - Ls * sp.Abs(sp.cos(sp.Symbol("alpha", real=True)))) == 0
    assert not in_ws1([1, 1, 2], 0.0, L_EXAM)          # r_d3
    assert in_ws1([0, 1.5, 4], 0.0, L_EXAM)            # r_d4, on the boundary
    assert in_ws1([0, 0, 3], np.pi / 2, L_EXAM)        # r_d2, radius ~0
    assert in_secondary_workspace([0, 1.5, 4], L_EXAM)
    assert not in_secondary_workspace([1, 1, 2], L_EXAM)
    assert reachable_alpha([2, 0, 0], L_EXAM) == [(-math.pi, math.pi)]
    rng = np.random.default_rng(5)
    for _ in range(500):
        p = rng.uniform(-2, 2, 3)
        alpha = rng.uniform(-np.pi, np.pi)
        inside = any(lo <= alpha <= hi for lo, hi in reachable_alpha(p, L_EXAM))
        margin = math.hypot(p[0], p[1]) - L_EXAM * abs(math.cos(alpha))
        if abs(margin) > 1e-9:
            assert inside == in_ws1(p, alpha, L_EXAM)
            assert inside == (inverse_kinematics([*p, alpha], L_EXAM).kind != "none")


# ---------------------------------------------------------- bad input
@pytest.mark.parametrize("r_d, L, match", [
    ([1, 2, 3], 1.5, "Expected r_d to hold 4 real numbers"),
    ([1, 2, 3, 4, 5], 1.5, "Expected r_d to hold 4 real numbers"),
    ([1, float("nan"), 3, 0], 1.5, r"Expected r_d\[1\] to be a finite real number"),
    ([1, 2, float("inf"), 0], 1.5, r"Expected r_d\[2\] to be a finite real number"),
    ([1, 2, 3, 0], 0.0, "Expected L to be positive"),
    ([1, 2, 3, 0], -1.0, "Expected L to be positive"),
    ([1, 2, 3, 0], float("nan"), "Expected L to be a finite real number"),
    ("abcd", 1.5, "Expected r_d to hold 4 real numbers"),
    (3.0, 1.5, "Expected r_d to hold 4 real numbers"),
    ({0.0, 1.5, 4.0, 0.1}, 1.5, "Expected r_d to hold 4 real numbers"),        # a set has no order
    ({"px": 0, "py": 1.5, "pz": 4, "alpha": 0}, 1.5, "Expected r_d to hold 4 real numbers"),  # nor do dict keys
    (range(4), 1.5, "Expected r_d to hold 4 real numbers"),
    (np.zeros((2, 2)), 1.5, "Expected r_d to hold 4 real numbers"),
    (sp.zeros(2, 2), 1.5, "Expected r_d to hold 4 real numbers"),
    ([1, 2, 3, 0], 1.5 + 0j, "Expected L to be a finite real number"),
])
def test_bad_input(r_d, L, match):
    with pytest.raises(ValueError, match=match):
        inverse_kinematics(r_d, L)


def test_bad_input_other_functions():
    with pytest.raises(ValueError, match="Expected q to hold 4 real numbers"):
        task_vector([0, 0, 0], 1.5)
    with pytest.raises(ValueError, match="Expected L to be positive"):
        task_vector([0, 0, 0, 0], -2)
    with pytest.raises(ValueError, match="Expected tol to be a finite real number >= 0"):
        inverse_kinematics([1, 2, 3, 0], 1.5, tol=-1e-9)
    with pytest.raises(ValueError, match=r"Expected r_d\[\d\] to be a number \(not a free symbol\)"):
        inverse_kinematics([sp.Symbol("x"), 2, 3, 0], 1.5)
    with pytest.raises(ValueError, match="Expected sign"):
        branch([1, 2, 3, 0], 1.5, 0)
    res = inverse_kinematics([1, 1, 2, 0], L_EXAM)
    with pytest.raises(ValueError, match="Expected a regular result"):
        res.q_plus
    with pytest.raises(ValueError, match="Expected a result with a free parameter"):
        res.family(0.0)


def test_vectors_of_every_accepted_kind():
    for r_d in ([0, 1.5, 4, 0], (0, 1.5, 4, 0), np.array([0, 1.5, 4, 0]), sp.Matrix([0, 1.5, 4, 0]),
                sp.Matrix([[0, 1.5, 4, 0]])):
        assert inverse_kinematics(r_d, L_EXAM).kind == "singular-single"
    with pytest.raises(ValueError, match="Expected q to hold 4 real numbers"):
        task_vector({0.0, 1.0, 2.0, 3.0}, 1.5)
    with pytest.raises(ValueError, match="Expected r_d to hold 4 real numbers"):
        branch({0.0, 1.0, 2.0, 3.0}, 1.5)


@pytest.mark.parametrize("call, match", [
    (lambda: in_ws1(["a", 1, 2], 0.0, L_EXAM), r"Expected p\[0\] to be a finite real number, got 'a'"),
    (lambda: in_ws1([1, None, 2], 0.0, L_EXAM), r"Expected p\[1\] to be a finite real number"),
    (lambda: in_ws1([1, 1], 0.0, L_EXAM), "Expected p to hold 3 real numbers"),
    (lambda: in_ws1({1.0, 2.0, 3.0}, 0.0, L_EXAM), "Expected p to hold 3 real numbers"),
    (lambda: in_ws1([1, 1, 2], "a", L_EXAM), "Expected alpha to be a finite real number"),
    (lambda: in_ws1([1, 1, 2], 0.0, L_EXAM, tol=float("nan")), "Expected tol to be a finite real number >= 0, got nan"),
    (lambda: in_ws1([1, 1, 2], 0.0, L_EXAM, tol=float("inf")), "Expected tol to be a finite real number"),
    (lambda: in_ws1([1, 1, 2], 0.0, L_EXAM, tol=-1e-9), "Expected tol to be a finite real number >= 0"),
    (lambda: in_ws1([sp.Symbol("x"), 1, 2], 0.0, L_EXAM), r"Expected p\[0\] to be a number"),
    (lambda: in_secondary_workspace([1, 1, 2], L_EXAM, tol=float("nan")), "Expected tol to be a finite real number"),
    (lambda: in_secondary_workspace([1, 1, 2], -1.0), "Expected L to be positive"),
    (lambda: reachable_alpha(["a", 1, 2], L_EXAM), r"Expected p\[0\] to be a finite real number, got 'a'"),
    (lambda: reachable_alpha([1, 1, float("nan")], L_EXAM), r"Expected p\[2\] to be a finite real number"),
    (lambda: reachable_alpha([1, 1, 2, 3], L_EXAM), "Expected p to hold 3 real numbers"),
    (lambda: reachable_alpha([1, 1, 2], sp.Symbol("L", positive=True)), "Expected L to be a number"),
    (lambda: inverse_kinematics([1, 2, 3, 0], L_EXAM, tol=float("nan")), "Expected tol to be a finite real number"),
])
def test_bad_input_workspace(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_result_is_frozen_and_prints():
    res = inverse_kinematics([2, 2, 4, -np.pi / 4], L_EXAM)
    with pytest.raises(AttributeError):
        res.kind = "none"
    assert str(res).startswith("regular: q+ = (1.9718, 5.0607, 2.6220, -0.7854), q- = (-0.4010, 5.0607, -2.6220, -0.7854)")
    assert all(type(x) is float for q in res.solutions for x in q)


def test_no_solution_is_missed_scipy_least_squares():
    """Independent route: a numerical solver started anywhere converges only to q+ or q- (mod 2 pi)."""
    from scipy.optimize import least_squares

    rng = np.random.default_rng(11)
    converged = total = 0
    for _ in range(30):
        q_true = np.r_[rng.uniform(-np.pi, np.pi), rng.uniform(-3, 3), rng.uniform(0.2, 3) * rng.choice([-1, 1]),
                       rng.uniform(-1.4, 1.4)]
        r_d = task_vector(q_true, L_EXAM)
        res = inverse_kinematics(r_d, L_EXAM)
        assert res.kind == "regular"
        for q0 in rng.uniform(-3, 3, (4, 4)):
            fit = least_squares(lambda x: task_vector(x, L_EXAM) - r_d, q0, xtol=1e-14, ftol=1e-14, gtol=1e-14)
            total += 1
            if np.max(np.abs(fit.fun)) > 1e-9:      # a local minimum that is not a solution
                continue
            converged += 1
            d = [np.abs(np.r_[math.remainder(fit.x[0] - s[0], 2 * math.pi), fit.x[1:] - np.array(s[1:])]).max()
                 for s in res.solutions]
            assert min(d) < 1e-6, (fit.x, res.solutions)
    # the check above must have run: most starts converge (all 120 do with this seed)
    assert total == 120 and converged >= 0.9 * total, (converged, total)


# ------------------------------------------------------- mutation-test kills
def test_boundaries_with_tol_zero():
    """The classes' inequalities at equality (tol = 0): the exam's r_d4 lies on the
    cylinder (margin exactly 0, so singular-single, not none or regular), and a
    target on z0 with alpha = pi/2 has rho + |c| = |c|, so tol = |c| (by hand:
    1.5 cos(pi/2) in floats) makes it singular-infinite, not none."""
    res = inverse_kinematics([0, 1.5, 4, 0], L=1.5, tol=0)
    assert res.kind == "singular-single" and res.measure == 0.0 and res.tol == 0.0
    tol = abs(1.5 * math.cos(math.pi / 2))                      # 9.18e-17
    res = inverse_kinematics([0, 0, 3, math.pi / 2], L=1.5, tol=tol)
    assert res.kind == "singular-infinite" and res.measure == -tol
    assert in_ws1([0, 1.5, 4], 0.0, 1.5, tol=0) and not in_ws1([0, 1.5 - 1e-12, 4], 0.0, 1.5, tol=0)
    assert reachable_alpha([0, 1.5, 4], 1.5) == [(-math.pi, math.pi)]   # rho = L: every alpha, one interval


def test_result_keeps_L_and_tol():
    res = inverse_kinematics([2, 2, 4, -math.pi / 4], L=1.5)
    assert res.L == 1.5 and res.tol == rppr.DEFAULT_TOL == 1e-9
    assert inverse_kinematics([2, 2, 4, -math.pi / 4], L=1.5, tol=1e-6).tol == 1e-6


def test_no_negative_zero_in_solutions():
    """alpha = -0.0 gives q4 = 0.0 (not -0.0): _py turns -0.0 into 0.0."""
    for res in (inverse_kinematics([2, 2, 4, -0.0], L=1.5), inverse_kinematics([0, 1.5, 1.5, -0.0], L=1.5)):
        for q in res.solutions:
            assert math.copysign(1.0, q[3]) == 1.0 and repr(q[3]) == "0.0"


def test_numeric_functions_refuse_a_free_L():
    L = sp.Symbol("L", positive=True)
    with pytest.raises(ValueError, match=r"^Expected L to be a number \(not a free symbol\), got L\.$"):
        inverse_kinematics([2, 2, 4, 0], L)
    with pytest.raises(ValueError, match=r"^Expected L to be a number \(not a free symbol\), got L\.$"):
        in_ws1([2, 2, 4], 0.0, L)
    res = inverse_kinematics([0, 0, 3, math.pi / 2], L=1.5)
    with pytest.raises(ValueError, match=r"^Expected q1 to be a number \(not a free symbol\), got t\.$"):
        res.family(sp.Symbol("t"))


def test_ws1_radius_is_a_plain_float_for_numbers():
    r = ws1_radius(math.pi / 3, 1.5)
    assert type(r) is float and r == pytest.approx(0.75)       # 1.5 cos(60 deg)
    assert type(ws1_radius(0, 2)) is float


def test_branch_messages_in_full():
    with pytest.raises(ValueError, match=(
            r"^Expected a target in the regular region p_x\^2 \+ p_y\^2 >= L\^2 cos\^2\(alpha\), "
            r"got r_d = \[1\.0, 1\.0, 2\.0, 0\.0\] with p_x\^2 \+ p_y\^2 - L\^2 cos\^2\(alpha\) = -0\.25 < 0; "
            r"use inverse_kinematics, which classifies the target\.$")):
        branch([1, 1, 2, 0], 1.5)
    with pytest.raises(ValueError, match=(
            r"^Expected a target where the regular branch is defined \(atan2 arguments not both 0\), "
            r"got r_d = \[0, 0, 3, pi/2\] with q3 = 0, atan2\(0, 0\): q1 is undefined; "
            r"use inverse_kinematics, which classifies the target\.$")):
        branch([0, 0, 3, sp.pi / 2], sp.Rational(3, 2))


def test_branch_atan2_guard_where_sympy_knows_zero_and_where_floats_underflow():
    """Symbols: the guard asks sympy (is_zero), not for a literal 0. Numbers: with
    L = 1e-160 at alpha = pi/2, c = L cos(alpha) ~ 6e-177 and c^2 underflows to 0,
    so p_x = p_y = 0 passes the radicand check and meets atan2(0, 0)."""
    z, a = sp.Symbol("z", zero=True), sp.Symbol("a", real=True)   # z.is_zero, yet z != 0 as an expression
    with pytest.raises(ValueError, match=r"^Expected a target where the regular branch is defined"):
        branch([z, 0, 3, a], sp.Rational(3, 2))                    # atan2(z sqrt(...), 3 z cos(a) / 2)
    for sign in (+1, -1):
        with pytest.raises(ValueError, match=r"^Expected a target where the regular branch is defined"):
            branch([0.0, 0.0, 3.0, math.pi / 2], 1e-160, sign)
