"""Tests of robotics1.rotations: Euler/RPY angles of all 24 conventions,
axis-angle, rotation checks, and the exam's Exercise 1 as reference values.

scipy's ``Rotation`` is the independent check (test-only dependency).
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import warnings

import numpy as np
import pytest
import sympy as sp
from scipy.spatial.transform import Rotation

from robotics1.checks import assert_printed
from robotics1.rotations import (
    CHECK_TOL,
    SEQUENCES,
    SINGULAR_TOL,
    AxisAngleSolution,
    EulerSolution,
    axis_angle_from_rotation,
    check_rotation,
    euler_from_rotation,
    rot_axis,
    rot_x,
    rot_y,
    rot_z,
    rotation_from_axis_angle,
    rotation_from_euler,
    scipy_sequence,
    skew,
)

CONVENTIONS = [(seq, axes) for seq in SEQUENCES for axes in ("moving", "fixed")]
RTOL = ATOL = 1e-12  # round trips on matrices


def proper(seq: str) -> bool:
    return seq[0] == seq[2]


def same_angles(a, b, atol=1e-9) -> bool:
    """Equal modulo 2 pi, entry by entry."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    return bool(np.all(np.abs(np.angle(np.exp(1j * d))) <= atol))


def max_err(A, B) -> float:
    return float(np.max(np.abs(np.asarray(A, dtype=float) - np.asarray(B, dtype=float))))


# --------------------------------------------------------------------------
# sequences, names, errors
# --------------------------------------------------------------------------

def test_the_twelve_sequences():
    assert len(SEQUENCES) == 12 and len(set(SEQUENCES)) == 12
    assert sum(proper(s) for s in SEQUENCES) == 6
    for s in SEQUENCES:
        assert s[0] != s[1] and s[1] != s[2] and set(s) <= set("XYZ")
    # every other 3-letter word over x, y, z is refused
    for word in map("".join, itertools.product("XYZ", repeat=3)):
        if word not in SEQUENCES:
            with pytest.raises(ValueError, match=rf"Expected sequence .* got '{word}'"):
                rotation_from_euler(word, (0.1, 0.2, 0.3))


@pytest.mark.parametrize("bad", ["XXY", "ZYY", "xy", "XYZX", "ABC", "", 3, None, ("Z", "X", "Y")])
def test_unknown_sequence_says_what_was_expected(bad):
    with pytest.raises(ValueError, match=r"Expected sequence to be 3 letters from x, y, z .*XYX.*ZYZ.*, got"):
        rotation_from_euler(bad, (0.1, 0.2, 0.3))
    with pytest.raises(ValueError, match=r"Expected sequence"):
        euler_from_rotation(np.eye(3), bad)


@pytest.mark.parametrize("bad", ["intrinsic", "extrinsic", "Moving axes", "", None])
def test_unknown_axes_word(bad):
    with pytest.raises(ValueError, match=r"Expected axes to be 'moving' .* or 'fixed' .*, got"):
        rotation_from_euler("ZXY", (0.1, 0.2, 0.3), axes=bad)
    with pytest.raises(ValueError, match=r"Expected axes"):
        euler_from_rotation(np.eye(3), "ZXY", axes=bad)


def test_case_insensitive():
    ang = (0.3, -1.1, 2.0)
    np.testing.assert_array_equal(rotation_from_euler("zxy", ang), rotation_from_euler("ZXY", ang))
    np.testing.assert_array_equal(rotation_from_euler("yXy", ang, axes="FIXED"),
                                  rotation_from_euler("YXY", ang, axes="fixed"))
    assert euler_from_rotation(rot_x(0.4), "zyz").sequence == "ZYZ"


@pytest.mark.parametrize("bad", [(0.1, 0.2), (0.1, 0.2, 0.3, 0.4), 0.5, "abc", (0.1, float("nan"), 0.3),
                                 (0.1, float("inf"), 0.3), (1j, 0.0, 0.0)])
def test_bad_angles(bad):
    with pytest.raises(ValueError, match=r"Expected angles"):
        rotation_from_euler("ZXY", bad)


def test_scipy_sequence_names():
    assert scipy_sequence("zxy") == "ZXY"
    assert scipy_sequence("YXY", axes="fixed") == "yxy"
    assert [scipy_sequence(s, "fixed") for s in SEQUENCES] == [s.lower() for s in SEQUENCES]


# --------------------------------------------------------------------------
# rotation_from_euler: definition, scipy, symbols
# --------------------------------------------------------------------------

@pytest.mark.parametrize("seq,axes", CONVENTIONS)
def test_direct_map_is_the_product_of_elementary_rotations(seq, axes):
    rng = np.random.default_rng(sum(map(ord, seq + axes)))
    for _ in range(20):
        a = rng.uniform(-np.pi, np.pi, 3)
        R1, R2, R3 = (rot_axis(s, v) for s, v in zip(seq, a))
        expected = R1 @ R2 @ R3 if axes == "moving" else R3 @ R2 @ R1
        np.testing.assert_allclose(rotation_from_euler(seq, a, axes), expected, rtol=0, atol=1e-15)
        # fixed abc with (p, q, r) == moving cba with (r, q, p)
        other = "fixed" if axes == "moving" else "moving"
        np.testing.assert_allclose(rotation_from_euler(seq[::-1], a[::-1], other), expected, atol=1e-15)


@pytest.mark.parametrize("seq,axes", CONVENTIONS)
def test_direct_map_agrees_with_scipy(seq, axes):
    rng = np.random.default_rng(7 + SEQUENCES.index(seq))
    for a in rng.uniform(-np.pi, np.pi, (50, 3)):
        expected = Rotation.from_euler(scipy_sequence(seq, axes), a).as_matrix()
        np.testing.assert_allclose(rotation_from_euler(seq, a, axes), expected, rtol=RTOL, atol=ATOL)


def test_direct_map_input_types():
    a = [0.1, -0.2, 0.3]
    ref = rotation_from_euler("XYZ", a)
    assert ref.dtype == np.float64 and ref.shape == (3, 3)
    for same in (tuple(a), np.array(a), np.array(a).reshape(3, 1), sp.Matrix([sp.Float(v) for v in a])):
        np.testing.assert_allclose(np.array(rotation_from_euler("XYZ", same), dtype=float), ref, atol=1e-15)
    np.testing.assert_array_equal(rotation_from_euler("XYZ", (0, 0, 0)), np.eye(3))


def test_symbolic_ZXY_is_the_exams_matrix():
    al, be, ga = sp.symbols("alpha beta gamma", real=True)
    c, s = sp.cos, sp.sin
    printed = sp.Matrix([
        [c(al) * c(ga) - s(al) * s(be) * s(ga), -s(al) * c(be), c(al) * s(ga) + s(al) * s(be) * c(ga)],
        [s(al) * c(ga) + c(al) * s(be) * s(ga), c(al) * c(be), s(al) * s(ga) - c(al) * s(be) * c(ga)],
        [-c(be) * s(ga), s(be), c(be) * c(ga)],
    ])
    R = rotation_from_euler("ZXY", (al, be, ga))
    assert isinstance(R, sp.MatrixBase)
    assert sp.simplify(R - printed) == sp.zeros(3, 3)


def test_symbolic_YXY_fixed_is_the_exams_matrix():
    phi, chi, psi = sp.symbols("phi chi psi", real=True)
    c, s = sp.cos, sp.sin
    printed = sp.Matrix([
        [c(phi) * c(psi) - s(phi) * c(chi) * s(psi), s(chi) * s(psi), s(phi) * c(psi) + c(phi) * c(chi) * s(psi)],
        [s(phi) * s(chi), c(chi), -c(phi) * s(chi)],
        [-c(phi) * s(psi) - s(phi) * c(chi) * c(psi), s(chi) * c(psi), c(phi) * c(chi) * c(psi) - s(phi) * s(psi)],
    ])
    R = rotation_from_euler("YXY", (phi, chi, psi), axes="fixed")
    assert sp.simplify(R - printed) == sp.zeros(3, 3)
    assert sp.simplify(R - rot_y(psi) * rot_x(chi) * rot_y(phi)) == sp.zeros(3, 3)


@pytest.mark.parametrize("seq,axes", CONVENTIONS)
def test_symbolic_and_numeric_from_one_definition(seq, axes):
    q = sp.symbols("q1:4", real=True)
    R = rotation_from_euler(seq, q, axes)
    values = (0.7, -0.4, 2.9)
    num = np.array(R.subs(dict(zip(q, values))).evalf(), dtype=float)
    np.testing.assert_allclose(num, rotation_from_euler(seq, values, axes), atol=1e-14)
    # a mix of a symbol and floats is symbolic
    mixed = rotation_from_euler(seq, (q[0], 0.5, sp.pi / 3), axes)
    assert isinstance(mixed, sp.MatrixBase) and mixed.free_symbols == {q[0]}


def test_exact_symbolic_values():
    R = rotation_from_euler("ZXY", (sp.pi / 2, sp.pi / 4, -sp.pi / 4))
    h = sp.sqrt(2) / 2
    expected = sp.Matrix([[sp.Rational(1, 2), -h, sp.Rational(1, 2)], [h, 0, -h],
                          [sp.Rational(1, 2), h, sp.Rational(1, 2)]])
    assert sp.simplify(R - expected) == sp.zeros(3, 3)


# --------------------------------------------------------------------------
# euler_from_rotation: round trips, scipy, ordering
# --------------------------------------------------------------------------

@pytest.mark.parametrize("seq,axes", CONVENTIONS)
def test_random_round_trips(seq, axes):
    """200 seeded round trips per convention (4800 in all)."""
    rng = np.random.default_rng(2024 + 31 * SEQUENCES.index(seq) + (axes == "fixed"))
    for a in rng.uniform(-np.pi, np.pi, (200, 3)):
        R = rotation_from_euler(seq, a, axes)
        sol = euler_from_rotation(R, seq, axes)
        assert sol.kind == "regular" and len(sol.solutions) == 2
        assert sol.sequence == seq and sol.axes == axes
        for triple in sol.solutions:
            assert all(-np.pi <= v <= np.pi for v in triple)
            np.testing.assert_allclose(rotation_from_euler(seq, triple, axes), R, rtol=RTOL, atol=ATOL)
        assert any(same_angles(triple, a) for triple in sol.solutions)
        # the + square root first; sigma is |sin| (proper) or |cos| (Tait-Bryan) of the middle angle
        first, second = sol.solutions[0][1], sol.solutions[1][1]
        f = math.sin if proper(seq) else math.cos
        assert f(first) > 0 > f(second)
        assert sol.measure == pytest.approx(abs(f(a[1])), abs=1e-12)


@pytest.mark.parametrize("seq,axes", CONVENTIONS)
def test_inverse_agrees_with_scipy(seq, axes):
    """scipy's as_euler returns one of the two regular solutions."""
    rng = np.random.default_rng(99 + SEQUENCES.index(seq))
    name = scipy_sequence(seq, axes)
    for a in rng.uniform(-np.pi, np.pi, (50, 3)):
        R = Rotation.from_euler(name, a).as_matrix()
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # regular: scipy does not warn
            theirs = Rotation.from_matrix(R).as_euler(name)
        sol = euler_from_rotation(R, seq, axes)
        assert any(same_angles(triple, theirs) for triple in sol.solutions)


def test_inverse_is_silent():
    """Neither case warns: the case is in the result."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert euler_from_rotation(rot_z(0.3) @ rot_x(0.2), "ZXZ").kind == "regular"
        assert euler_from_rotation(rot_z(0.3), "ZXZ").kind == "singular"


def test_solution_is_frozen():
    sol = euler_from_rotation(rot_z(0.3) @ rot_x(0.2), "ZXZ")
    assert isinstance(sol, EulerSolution)
    with pytest.raises(dataclasses.FrozenInstanceError):
        sol.kind = "singular"
    with pytest.raises(ValueError, match="Expected a result with a free parameter"):
        sol.family(0.0)


# --------------------------------------------------------------------------
# singular and near-singular cases (compare matrices, not angles)
# --------------------------------------------------------------------------

def singular_middles(seq):
    return (0.0, np.pi) if proper(seq) else (np.pi / 2, -np.pi / 2)


@pytest.mark.parametrize("seq,axes", CONVENTIONS)
def test_exactly_singular(seq, axes):
    rng = np.random.default_rng(5 + SEQUENCES.index(seq))
    for middle in singular_middles(seq):
        for _ in range(10):
            a, c = rng.uniform(-np.pi, np.pi, 2)
            R = rotation_from_euler(seq, (a, middle, c), axes)
            sol = euler_from_rotation(R, seq, axes)
            assert sol.kind == "singular" and sol.solutions == ()
            assert sol.measure <= SINGULAR_TOL
            assert sol.middle == pytest.approx(middle)
            combo = a + c if sol.combination == "sum" else a - c
            assert same_angles(sol.value, combo)
            for t in (-3.0, -1.0, 0.0, 0.5, a, 2.5):
                member = sol.family(t)
                assert member[0] == t
                np.testing.assert_allclose(rotation_from_euler(seq, member, axes), R, rtol=RTOL, atol=ATOL)
            np.testing.assert_allclose(rotation_from_euler(seq, sol.family(0.0), axes), R, atol=ATOL)
            assert sol.family(0.0)[0] == 0.0
            # scipy warns and chooses; its choice is one member of our family
            with pytest.warns(UserWarning, match="Gimbal lock"):
                theirs = Rotation.from_matrix(R).as_euler(scipy_sequence(seq, axes))
            assert same_angles(sol.family(theirs[0]), theirs, atol=1e-7)


def test_which_combination_is_fixed():
    # proper Euler: middle 0 -> sum, middle pi -> difference
    assert euler_from_rotation(rotation_from_euler("ZXZ", (0.5, 0.0, 0.2)), "ZXZ").combination == "sum"
    sol = euler_from_rotation(rotation_from_euler("ZXZ", (0.5, np.pi, 0.2)), "ZXZ")
    assert (sol.combination, round(sol.value, 12), sol.middle) == ("difference", 0.3, pytest.approx(np.pi))
    # fixed axes: the combination is read in the order of the given angles
    sol = euler_from_rotation(rotation_from_euler("YXY", (0.5, np.pi, 0.2), "fixed"), "YXY", "fixed")
    assert (sol.combination, round(sol.value, 12)) == ("difference", 0.3)
    # Tait-Bryan: ZYX with middle +pi/2 -> difference, -pi/2 -> sum (the parity of ZYX is odd)
    sol = euler_from_rotation(rotation_from_euler("ZYX", (0.5, np.pi / 2, 0.2)), "ZYX")
    assert (sol.combination, round(sol.value, 12)) == ("difference", 0.3)
    sol = euler_from_rotation(rotation_from_euler("ZYX", (0.5, -np.pi / 2, 0.2)), "ZYX")
    assert (sol.combination, round(sol.value, 12)) == ("sum", 0.7)


def test_symbolic_family():
    sol = euler_from_rotation(rot_z(0.7), "ZXZ")
    t = sp.Symbol("t", real=True)
    first, middle, third = sol.family(t)
    assert first == t and middle == 0.0
    assert sp.simplify(first + third - 0.7) == 0


@pytest.mark.parametrize("seq,axes", CONVENTIONS)
@pytest.mark.parametrize("offset", [1e-9, -1e-9, 1e-7, -1e-6])
def test_near_singular_is_regular_and_accurate(seq, axes, offset):
    rng = np.random.default_rng(11 + SEQUENCES.index(seq))
    for middle in singular_middles(seq):
        for _ in range(5):
            a, c = rng.uniform(-np.pi, np.pi, 2)
            R = rotation_from_euler(seq, (a, middle + offset, c), axes)
            sol = euler_from_rotation(R, seq, axes)
            assert sol.kind == "regular"
            assert sol.measure == pytest.approx(abs(offset), rel=1e-6)
            for triple in sol.solutions:
                np.testing.assert_allclose(rotation_from_euler(seq, triple, axes), R, rtol=RTOL, atol=ATOL)


@pytest.mark.parametrize("seq,axes", CONVENTIONS)
def test_the_tolerance_decides_the_case(seq, axes):
    middle = singular_middles(seq)[0]
    R = rotation_from_euler(seq, (0.4, middle + 1e-9, -1.3), axes)
    assert euler_from_rotation(R, seq, axes).kind == "regular"  # default tol 1e-10
    sol = euler_from_rotation(R, seq, axes, tol=1e-8)
    assert sol.kind == "singular" and sol.tol == 1e-8
    # any member reproduces R to within about sigma
    for t in (0.0, 1.0):
        assert max_err(rotation_from_euler(seq, sol.family(t), axes), R) < 3e-9


def test_no_nan_anywhere():
    rng = np.random.default_rng(3)
    for seq, axes in CONVENTIONS:
        for middle in singular_middles(seq) + (0.3,):
            for offset in (0.0, 1e-15, 1e-12, 1e-9):
                R = rotation_from_euler(seq, (rng.uniform(-3, 3), middle + offset, rng.uniform(-3, 3)), axes)
                sol = euler_from_rotation(R, seq, axes)
                values = [v for s in sol.solutions for v in s] + [sol.measure]
                values += [sol.middle, sol.value] if sol.kind == "singular" else []
                assert np.all(np.isfinite(values))


# --------------------------------------------------------------------------
# Exercise 1 of the exam: reference values
# --------------------------------------------------------------------------

@pytest.fixture(scope="module")
def exam():
    R_i = rotation_from_euler("ZXY", (np.pi / 2, np.pi / 4, -np.pi / 4))
    R_f = rotation_from_axis_angle((0.0, -np.sqrt(2) / 2, np.sqrt(2) / 2), np.pi / 6)
    return R_i, R_f, R_i.T @ R_f


def test_exam_matrices(exam):
    R_i, R_f, R_if = exam
    assert_printed(R_i, [[0.5000, -0.7071, 0.5000], [0.7071, 0, -0.7071], [0.5000, 0.7071, 0.5000]],
                   decimals=4, name="R_i")
    assert_printed(R_f, [[0.8660, -0.3536, -0.3536], [0.3536, 0.9330, -0.0670], [0.3536, -0.0670, 0.9330]],
                   decimals=4, name="R_f")
    assert_printed(R_if, [[0.8598, 0.4495, 0.2424], [-0.3624, 0.2026, 0.9097], [0.3598, -0.8700, 0.3371]],
                   decimals=4, name="R_if")


def test_exam_YXY_inverse(exam):
    R_i, R_f, R_if = exam
    sol = euler_from_rotation(R_if, "YXY", axes="fixed")
    assert sol.kind == "regular"
    assert_printed(sol.measure, 0.9793, decimals=4, name="sigma")
    # the exam's formula: sigma = sqrt(R21^2 + R23^2)
    assert sol.measure == pytest.approx(math.hypot(R_if[1, 0], R_if[1, 2]), abs=1e-15)
    assert_printed(sol.solutions[0], [-2.7625, 1.3668, 2.6647], decimals=4, name="(phi+, chi+, psi+)")
    assert_printed(sol.solutions[1], [0.3791, -1.3668, -0.4769], decimals=4, name="(phi-, chi-, psi-)")
    # the exam's formulas for the + solution
    R = R_if
    phi, chi, psi = sol.solutions[0]
    assert chi == pytest.approx(math.atan2(math.hypot(R[1, 0], R[1, 2]), R[1, 1]), abs=1e-15)
    assert phi == pytest.approx(math.atan2(R[1, 0], -R[1, 2]), abs=1e-15)
    assert psi == pytest.approx(math.atan2(R[0, 1], R[2, 1]), abs=1e-15)
    for triple in sol.solutions:
        np.testing.assert_allclose(R_i @ rotation_from_euler("YXY", triple, "fixed") @ R_f.T, np.eye(3),
                                   atol=1e-14)


def test_exam_exact_symbolic(exam):
    R_i = rotation_from_euler("ZXY", (sp.pi / 2, sp.pi / 4, -sp.pi / 4))
    R_f = rotation_from_axis_angle((0, -sp.sqrt(2) / 2, sp.sqrt(2) / 2), sp.pi / 6)
    R_if = R_i.T * R_f
    np.testing.assert_allclose(np.array(R_if.evalf(), dtype=float), exam[2], atol=1e-15)
    # the inverse accepts an exact sympy matrix (evaluated to floats)
    sol = euler_from_rotation(R_if, "YXY", axes="fixed")
    assert_printed(sol.solutions[1], [0.3791, -1.3668, -0.4769], decimals=4)


# --------------------------------------------------------------------------
# axis-angle
# --------------------------------------------------------------------------

def random_unit(rng):
    r = rng.normal(size=3)
    return r / np.linalg.norm(r)


def test_rodrigues_symbolic_is_the_textbook_formula():
    rx, ry, rz, th = sp.symbols("r_x r_y r_z theta", real=True)
    c, s = sp.cos(th), sp.sin(th)
    r = sp.Matrix([rx, ry, rz])
    printed = r * r.T + (sp.eye(3) - r * r.T) * c + skew(r) * s
    textbook = sp.Matrix([
        [rx**2 * (1 - c) + c, rx * ry * (1 - c) - rz * s, rx * rz * (1 - c) + ry * s],
        [rx * ry * (1 - c) + rz * s, ry**2 * (1 - c) + c, ry * rz * (1 - c) - rx * s],
        [rx * rz * (1 - c) - ry * s, ry * rz * (1 - c) + rx * s, rz**2 * (1 - c) + c],
    ])
    R = rotation_from_axis_angle((rx, ry, rz), th)
    assert sp.simplify(R - printed) == sp.zeros(3, 3)
    assert sp.simplify(R - textbook) == sp.zeros(3, 3)
    assert sp.simplify(rotation_from_axis_angle((1, 0, 0), th) - rot_x(th)) == sp.zeros(3, 3)


def test_rodrigues_agrees_with_scipy_and_elementary():
    rng = np.random.default_rng(17)
    for _ in range(500):
        r, th = random_unit(rng), rng.uniform(-np.pi, np.pi)
        np.testing.assert_allclose(rotation_from_axis_angle(r, th), Rotation.from_rotvec(th * r).as_matrix(),
                                   rtol=RTOL, atol=ATOL)
    for axis, rot in zip(np.eye(3), (rot_x, rot_y, rot_z)):
        np.testing.assert_allclose(rotation_from_axis_angle(axis, 0.8), rot(0.8), atol=1e-15)


def test_axis_must_be_unit():
    with pytest.raises(ValueError, match=r"Expected r to be a unit vector .* got \|r\| = 1.41421; pass r / \|r\|"):
        rotation_from_axis_angle((1.0, 1.0, 0.0), 0.3)
    with pytest.raises(ValueError, match=r"Expected r to be a unit vector \(\|r\| = 1 exactly\), got \|r\| = sqrt\(2\)"):
        rotation_from_axis_angle((1, 1, 0), sp.pi / 3)
    with pytest.raises(ValueError, match=r"Expected r to hold 3 real numbers"):
        rotation_from_axis_angle((1.0, 0.0), 0.3)
    with pytest.raises(ValueError, match=r"Expected theta to be a finite real number"):
        rotation_from_axis_angle((1.0, 0.0, 0.0), float("nan"))
    # within the tolerance is accepted, not renormalised
    rotation_from_axis_angle((1.0 + 1e-12, 0.0, 0.0), 0.3)
    with pytest.raises(ValueError):
        rotation_from_axis_angle((1.0 + 1e-6, 0.0, 0.0), 0.3)
    rotation_from_axis_angle((1.0 + 1e-6, 0.0, 0.0), 0.3, unit_tol=1e-5)


def pairs(sol):
    """The axis-angle solutions (rx, ry, rz, theta) as (axis array, theta) pairs."""
    return [(np.array(s[:3]), s[3]) for s in sol.solutions]


def test_axis_angle_round_trips():
    rng = np.random.default_rng(23)
    for _ in range(2000):
        r, th = random_unit(rng), rng.uniform(-np.pi, np.pi)
        R = rotation_from_axis_angle(r, th)
        sol = axis_angle_from_rotation(R)
        assert isinstance(sol, AxisAngleSolution) and sol.kind == "regular" and sol.case == "regular"
        assert 0 < sol.theta < np.pi
        (r1, t1), (r2, t2) = pairs(sol)
        np.testing.assert_allclose(r2, -r1)
        assert t2 == -t1
        for axis, angle in pairs(sol):
            np.testing.assert_allclose(rotation_from_axis_angle(axis, angle), R, rtol=RTOL, atol=ATOL)
        assert any(np.allclose(axis * angle, r * th, atol=1e-9) for axis, angle in pairs(sol))
        np.testing.assert_allclose(np.array(sol.axis) * sol.theta, Rotation.from_matrix(R).as_rotvec(), atol=1e-9)


def test_axis_angle_theta_zero():
    for R in (np.eye(3), rotation_from_axis_angle((0.0, 0.6, 0.8), 1e-13)):
        sol = axis_angle_from_rotation(R)
        assert (sol.kind, sol.case, sol.theta, sol.axis, sol.solutions) == ("singular", "theta=0", 0.0, None, ())
        assert "undefined" in sol.describe()


def test_axis_angle_theta_pi():
    rng = np.random.default_rng(29)
    for _ in range(200):
        r = random_unit(rng)
        for th in (np.pi, -np.pi, np.pi - 1e-13):
            R = rotation_from_axis_angle(r, th)
            sol = axis_angle_from_rotation(R)
            assert sol.case == "theta=pi" and sol.theta == np.pi
            (r1, t1), (r2, t2) = pairs(sol)
            assert t1 == t2 == np.pi
            np.testing.assert_allclose(r2, -r1)
            assert min(max_err(r1, r), max_err(r1, -r)) < 1e-12
            for axis, angle in pairs(sol):
                assert max_err(rotation_from_axis_angle(axis, angle), R) < 1e-12


@pytest.mark.parametrize("th", [1e-9, -1e-9, np.pi - 1e-9, -np.pi + 1e-9, 1e-6, np.pi - 1e-6])
def test_axis_angle_near_singular_is_regular_and_accurate(th):
    rng = np.random.default_rng(31)
    for _ in range(50):
        r = random_unit(rng)
        R = rotation_from_axis_angle(r, th)
        sol = axis_angle_from_rotation(R)
        assert sol.kind == "regular"
        for axis, angle in pairs(sol):
            np.testing.assert_allclose(rotation_from_axis_angle(axis, angle), R, rtol=RTOL, atol=ATOL)
        # the axis itself is accurate (it is well defined here)
        assert min(max_err(sol.axis, r), max_err(sol.axis, -r)) < 1e-6


def test_axis_angle_of_the_exam(exam):
    sol = axis_angle_from_rotation(exam[1])
    assert sol.kind == "regular"
    assert sol.theta == pytest.approx(np.pi / 6, abs=1e-15)
    np.testing.assert_allclose(sol.axis, [0, -np.sqrt(2) / 2, np.sqrt(2) / 2], atol=1e-15)


# --------------------------------------------------------------------------
# check_rotation
# --------------------------------------------------------------------------

def test_check_rotation_accepts_rotations():
    R = rotation_from_euler("ZXY", (0.1, 0.2, 0.3))
    np.testing.assert_array_equal(check_rotation(R), R)
    assert check_rotation(R.tolist()).dtype == np.float64
    exact = rotation_from_euler("ZXY", (sp.pi / 2, sp.pi / 4, -sp.pi / 4))
    np.testing.assert_allclose(check_rotation(exact), rotation_from_euler("ZXY", (np.pi / 2, np.pi / 4, -np.pi / 4)),
                               atol=1e-15)
    a = sp.Symbol("a", real=True)
    ca, sa = sp.cos(a), sp.sin(a)
    by_hand = sp.Matrix([[ca, -sa * ca, sa**2], [sa, ca**2, -sa * ca], [0, sa, ca]])  # Rz(a) Rx(a) multiplied out
    checked = check_rotation(by_hand)  # a symbolic rotation passes, returned as given
    assert isinstance(checked, sp.MatrixBase) and sp.simplify(checked - rot_z(a) * rot_x(a)) == sp.zeros(3, 3)
    with pytest.raises(ValueError, match=r"Expected R\^T R = I"):  # one entry off: refused
        check_rotation(by_hand + sp.Matrix([[0, 0, 0], [0, 0, 0], [0, 0, sa / 10]]))
    # 4-decimal matrices need an explicit tolerance
    printed = [[0.8598, 0.4495, 0.2424], [-0.3624, 0.2026, 0.9097], [0.3598, -0.8700, 0.3371]]
    with pytest.raises(ValueError, match="orthonormal"):
        check_rotation(printed)
    check_rotation(printed, tol=1e-3)
    assert CHECK_TOL == 1e-9


@pytest.mark.parametrize("bad,message", [
    (np.eye(2), r"Expected R to be a 3x3 matrix, got shape \(2, 2\)"),
    (np.eye(4), r"got shape \(4, 4\)"),
    (np.ones(3), r"got shape \(3,\)"),
    ([[1, 0, 0], [0, 1]], r"Expected R to be a 3x3 matrix"),
    (sp.eye(2), r"got shape \(2, 2\)"),
    ("eye", r"Expected R to be a 3x3 matrix, got shape \(\)"),
    (np.full((3, 3), "a"), r"Expected R\[0, 0\] to be a finite real number"),
    (np.eye(3) * 1j, r"Expected R\[0, 0\] to be a finite real number"),
    (np.array([[np.nan, 0, 0], [0, 1, 0], [0, 0, 1]]), r"Expected R\[0, 0\] to be a finite real number"),
    (np.array([[np.inf, 0, 0], [0, 1, 0], [0, 0, 1]]), r"Expected R\[0, 0\] to be a finite real number"),
    (np.diag([1.0, 1.0, -1.0]), r"Expected det R = \+1 \(a rotation\), got det R = -1 \(a reflection\)"),
    (-rot_z(0.3), r"got det R = -1 \(a reflection\)"),
    (2 * np.eye(3), r"Expected R to be orthonormal \(max \|R\^T R - I\| <= 1e-09\), got max \|R\^T R - I\| = 3"),
    (np.eye(3) + 1e-6, r"Expected R to be orthonormal"),
    (np.zeros((3, 3)), r"Expected R to be orthonormal"),
    (sp.Matrix([[sp.Symbol("a"), 0, 0], [0, 1, 0], [0, 0, 1]]), r"Expected R\^T R = I"),
])
def test_check_rotation_errors(bad, message):
    with pytest.raises(ValueError, match=message):
        check_rotation(bad)


def test_inverse_maps_check_their_input():
    a = sp.Symbol("a")
    for f in (lambda R: euler_from_rotation(R, "ZXZ"), axis_angle_from_rotation):
        with pytest.raises(ValueError, match=r"Expected det R = \+1"):
            f(np.diag([-1.0, 1.0, 1.0]))
        with pytest.raises(ValueError, match=r"Expected R\[0\]\[0\] to be a number \(not a free symbol\), got cos\(a\)"):
            f(rot_z(a))
        with pytest.raises(ValueError, match=r"got shape"):
            f(np.eye(2))
    # a loose check tolerance for a matrix copied from a text
    printed = [[0.8598, 0.4495, 0.2424], [-0.3624, 0.2026, 0.9097], [0.3598, -0.8700, 0.3371]]
    sol = euler_from_rotation(printed, "YXY", axes="fixed", check_tol=1e-3)
    assert_printed(sol.solutions[0], [-2.7625, 1.3668, 2.6647], decimals=3)


def test_describe():
    R_if = rotation_from_euler("YXY", (0.3791, -1.3668, -0.4769), axes="fixed")
    text = euler_from_rotation(R_if, "YXY", axes="fixed").describe()
    assert text.startswith("YXY (fixed axes): regular, sigma = 0.979") and "(0.3791, -1.3668, -0.4769)" in text
    text = euler_from_rotation(rot_z(0.7), "ZXZ").describe()
    assert "singular" in text and "first + third = 0.7000" in text
    assert "theta = pi" in axis_angle_from_rotation(rot_y(np.pi)).describe()
    assert axis_angle_from_rotation(rot_y(0.5)).describe().startswith("regular: theta = 0.5000 rad")


# --------------------------------------------------------------------------
# tolerances and skew: bad values say what was expected
# --------------------------------------------------------------------------

TOL_TAKERS = {
    "check_rotation(tol)": lambda t: check_rotation(np.eye(3), tol=t),
    "euler_from_rotation(tol)": lambda t: euler_from_rotation(rot_z(0.7), "ZXZ", tol=t),
    "euler_from_rotation(check_tol)": lambda t: euler_from_rotation(np.eye(3), "ZXZ", check_tol=t),
    "axis_angle_from_rotation(tol)": lambda t: axis_angle_from_rotation(np.eye(3), tol=t),
    "axis_angle_from_rotation(check_tol)": lambda t: axis_angle_from_rotation(np.eye(3), check_tol=t),
    "rotation_from_axis_angle(unit_tol)": lambda t: rotation_from_axis_angle((1.0, 0.0, 0.0), 0.3, unit_tol=t),
}


@pytest.mark.parametrize("taker", TOL_TAKERS, ids=list(TOL_TAKERS))
@pytest.mark.parametrize("bad", [-1, -1e-12, float("nan"), float("inf"), "1e-9", None, True, 1j, sp.Symbol("t")],
                         ids=repr)
def test_every_tolerance_must_be_a_finite_real_at_least_zero(taker, bad):
    name = taker.split("(")[1].rstrip(")")
    with pytest.raises(ValueError, match=rf"Expected {name} to be a finite real number >= 0, got "):
        TOL_TAKERS[taker](bad)


@pytest.mark.parametrize("taker", TOL_TAKERS, ids=list(TOL_TAKERS))
@pytest.mark.parametrize("good", [0, 0.0, 1e-3, np.float32(1e-3), np.array(1e-6), sp.Rational(1, 1000)], ids=repr)
def test_valid_tolerances_are_accepted(taker, good):
    TOL_TAKERS[taker](good)


def test_bad_tolerances_no_longer_give_wrong_results():
    # a negative tol made every "sigma <= tol" false: "regular" with a NaN axis / sigma = 0
    with pytest.raises(ValueError, match=r"Expected tol to be a finite real number >= 0, got -1"):
        axis_angle_from_rotation(np.eye(3), tol=-1)
    with pytest.raises(ValueError, match=r"Expected tol to be a finite real number >= 0, got -1"):
        euler_from_rotation(rot_z(0.7), "ZXZ", tol=-1)
    # a NaN tolerance turned the checks off
    with pytest.raises(ValueError, match=r"Expected check_tol to be a finite real number >= 0, got nan"):
        euler_from_rotation(2 * np.eye(3), "ZXZ", check_tol=float("nan"))
    with pytest.raises(ValueError, match=r"Expected tol to be a finite real number >= 0, got nan"):
        check_rotation(np.ones((3, 3)), tol=float("nan"))
    with pytest.raises(ValueError, match=r"Expected unit_tol to be a finite real number >= 0, got nan"):
        rotation_from_axis_angle((2.0, 0.0, 0.0), 0.3, unit_tol=float("nan"))
    # the boundary tol = 0 is valid: exactly singular data stays singular
    assert euler_from_rotation(rot_z(0.7), "ZXZ", tol=0).kind == "singular"
    assert axis_angle_from_rotation(np.eye(3), tol=0).case == "theta=0"


def test_symbolic_check_compares_constant_entries_with_tol():
    # a block typed at 4 decimals next to a symbolic entry: R^T R - I simplifies to
    # constants of size 8e-5, accepted with tol=1e-3 (as for a numeric matrix), refused by default
    a = sp.Symbol("a", real=True)
    c, s = 0.9553, 0.2955  # cos 0.3, sin 0.3 at 4 decimals
    R = sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, sp.sin(a)**2 + sp.cos(a)**2]])
    assert check_rotation(R, tol=1e-3) is R
    with pytest.raises(ValueError, match=r"Expected R\^T R = I"):
        check_rotation(R)
    assert check_rotation(np.array(R.subs(a, 0.4), dtype=float), tol=1e-3).shape == (3, 3)


# plain ids: node ids must survive a command line (mutmut passes them to pytest)
@pytest.mark.parametrize("bad", [3.0, None, "abc", (1.0, 2.0), [1, 2, 3, 4], np.zeros((2, 2)), (1.0, float("nan"), 0.0)],
                         ids=["float", "None", "str", "2-tuple", "4-list", "2x2", "nan"])
def test_skew_bad_input(bad):
    with pytest.raises(ValueError, match=r"Expected v to hold 3 real numbers|Expected v\[1\] to be a finite real"):
        skew(bad)


def test_skew_is_the_cross_product():
    rng = np.random.default_rng(37)
    for v, w in zip(rng.normal(size=(50, 3)), rng.normal(size=(50, 3))):
        S = skew(v)
        np.testing.assert_allclose(S @ w, np.cross(v, w), atol=1e-14)
        np.testing.assert_array_equal(S, -S.T)
        np.testing.assert_array_equal(skew(v.reshape(3, 1)), S)
        np.testing.assert_array_equal(skew(tuple(v)), S)
    x, y, z = sp.symbols("x y z", real=True)
    assert skew(sp.Matrix([x, y, z])) == sp.Matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])


@pytest.mark.parametrize("seq,axes", CONVENTIONS)
@pytest.mark.parametrize("offset", [1e-9, -1e-8, 1e-7, -1e-6])
def test_near_singular_matrices_from_scipy_quaternions(seq, axes, offset):
    """Near-singular matrices built by scipy (through quaternions, so with
    their own rounding, unlike rotation_from_euler): the solutions reproduce
    them to 1e-14. Without the correction that reads the well-conditioned sum
    or difference of the outer angles from the matrix, errors reach ~1e-7."""
    rng = np.random.default_rng(101 + SEQUENCES.index(seq))
    for middle in singular_middles(seq):
        for _ in range(5):
            a, c = rng.uniform(-np.pi, np.pi, 2)
            R = Rotation.from_euler(scipy_sequence(seq, axes), (a, middle + offset, c)).as_matrix()
            sol = euler_from_rotation(R, seq, axes)
            assert sol.kind == "regular"
            for triple in sol.solutions:
                back = Rotation.from_euler(scipy_sequence(seq, axes), triple).as_matrix()
                assert max_err(back, R) < 1e-14, (triple, max_err(back, R))


# ------------------------------------------------------- mutation-test kills
def test_axis_angle_results_carry_measure_tol_fixed_and_free():
    """|sin theta| as the measure, the tol given, theta among the fixed values,
    in each of the three cases (values by hand: sin 0.5; 0; 0)."""
    sol = axis_angle_from_rotation(rot_x(0.5), tol=1e-8)
    assert sol.measure == pytest.approx(math.sin(0.5), abs=1e-15) and sol.tol == 1e-8
    assert sol.fixed == (("theta", pytest.approx(0.5, abs=1e-15)),) and sol.free == ()
    sol = axis_angle_from_rotation(np.eye(3), tol=1e-8)
    assert (sol.measure, sol.tol, sol.fixed, sol.free) == (0.0, 1e-8, (("theta", 0.0),), ("r",))
    sol = axis_angle_from_rotation(np.diag([-1.0, -1.0, 1.0]), tol=1e-8)
    assert (sol.measure, sol.tol, sol.fixed, sol.free) == (0.0, 1e-8, (("theta", math.pi),), ())
    for theta in (1e-12, math.pi - 1e-12):                  # singular within tol, |sin theta| = 1e-12 > 0
        sol = axis_angle_from_rotation(rot_x(theta), tol=1e-8)
        assert sol.kind == "singular" and sol.measure == pytest.approx(1e-12, rel=1e-3, abs=0)


def test_axis_angle_tol_zero_and_check_tol():
    """sin theta = 0 exactly is singular even with tol = 0 (theta = pi about z);
    check_tol reaches check_rotation, and the axis from a rounded matrix is a unit vector."""
    sol = axis_angle_from_rotation(np.diag([-1.0, -1.0, 1.0]), tol=0)
    assert sol.case == "theta=pi" and sol.solutions == ((0.0, 0.0, 1.0, math.pi), (0.0, 0.0, -1.0, math.pi))
    R = np.round(Rotation.from_rotvec([1.0, 2.0, 2.0]).as_matrix(), 4)      # theta = 3 about (1, 2, 2)/3
    with pytest.raises(ValueError, match="orthonormal"):
        axis_angle_from_rotation(R)
    sol = axis_angle_from_rotation(R, check_tol=1e-3)
    assert np.linalg.norm(sol.axis) == pytest.approx(1.0, abs=1e-15)
    np.testing.assert_allclose(sol.axis, np.array([1, 2, 2]) / 3, atol=1e-3)


def test_axis_angle_family_checks_r():
    sol = axis_angle_from_rotation(np.eye(3))
    got = sol.family((sp.Integer(0), 1, 0))
    assert got == (0.0, 1.0, 0.0, 0.0) and all(type(v) is float for v in got)
    with pytest.raises(ValueError, match=r"^Expected r to be a unit vector, got \|r\| = 1\.41421\.$"):
        sol.family((1, 1, 0))
    with pytest.raises(ValueError, match=r"^Expected r to hold 3 real numbers, got \(1, 0\)\.$"):
        sol.family((1, 0))
    with pytest.raises(ValueError, match=r"^Expected r\[0\] to be a number \(not a free symbol\), got x\.$"):
        sol.family((sp.Symbol("x"), 0, 0))


def test_axis_angle_solution_has_no_negative_zero_in_the_axis():
    sol = AxisAngleSolution(kind="regular", theta=0.5, axis=(-0.0, 0.0, 1.0), solutions=((0.0, 0.0, 1.0, 0.5),))
    assert repr(sol.axis) == "(0.0, 0.0, 1.0)"


def test_euler_result_fields():
    sol = euler_from_rotation(Rotation.from_euler("ZYZ", [0.1, 0.2, 0.3]).as_matrix(), "ZYZ", tol=1e-6)
    assert sol.kind == "regular" and sol.tol == 1e-6
    sol = euler_from_rotation(np.eye(3), "ZYZ")
    assert sol.kind == "singular" and sol.free == ("first",)


def test_check_rotation_symbolic_messages_and_tol_zero():
    a = sp.Symbol("a", real=True)
    check_rotation(rot_z(a), tol=0)                         # R^T R - I simplifies to exact zeros
    with pytest.raises(ValueError, match=r"^Expected R to be a 3x3 matrix, got shape \(2, 2\)\.$"):
        check_rotation(sp.Matrix([[a, 0], [0, 1]]))
    with pytest.raises(ValueError, match=r"^Expected R\^T R = I \(orthonormal\), got a matrix for which sympy "
                                         r"cannot show it\.$"):
        check_rotation(sp.diag(1, 1, a))


def test_bad_sequence_and_axes_messages_in_full():
    with pytest.raises(ValueError, match=r"^Expected axes to be 'moving' \(Euler angles, about the current axes\) or "
                                         r"'fixed' \(RPY angles, about the axes of the initial frame\), got 'x'\.$"):
        rotation_from_euler("ZYZ", [0, 0, 0], axes="x")
    with pytest.raises(ValueError, match=r"^Expected sequence to be 3 letters from x, y, z with no two consecutive "
                                         r"equal \(one of XYX, XYZ, .*, ZYZ; case does not matter\), got 'ZZY'\.$"):
        rotation_from_euler("ZZY", [0, 0, 0])


def test_check_rotation_det_messages():
    a = sp.Symbol("a", real=True)
    with pytest.raises(ValueError, match=r"^Expected det R = \+1 \(a rotation\), got a matrix for which sympy "
                                         r"cannot show it\.$"):
        check_rotation(rot_z(a) * sp.diag(1, 1, -1))          # orthonormal, det = -1
    with pytest.raises(ValueError, match=r"^Expected det R = \+1 \(a rotation\), got det R = -0\.5 \(a reflection\)\.$"):
        check_rotation(np.diag([1.0, 1.0, -0.5]))             # |det + 1| = 0.5: still called a reflection
    for d in (-0.2, -2.0):                                    # det < 0 but far from -1: not orthonormal
        with pytest.raises(ValueError, match=r"^Expected R to be orthonormal"):
            check_rotation(np.diag([1.0, 1.0, d]))
    # a float rotation whose det is off 1 by more than its R^T R - I (numpy's rounding, searched for)
    for seed in range(200):
        A = Rotation.random(random_state=seed).as_matrix()
        err, det = float(np.max(np.abs(A.T @ A - np.eye(3)))), float(np.linalg.det(A))
        if abs(det - 1) > err:
            break
    else:
        pytest.skip("no float rotation with |det - 1| > max|R^T R - I| among 200")
    with pytest.raises(ValueError, match=r"^Expected det R = \+1 \(a rotation\), got det R = 1\.$"):
        check_rotation(A, tol=(err + abs(det - 1)) / 2)


# the exact products of elementary rotations (sympy), for matrices with exact zeros
def exact_rx(t):
    return sp.Matrix([[1, 0, 0], [0, sp.cos(t), -sp.sin(t)], [0, sp.sin(t), sp.cos(t)]])


def exact_ry(t):
    return sp.Matrix([[sp.cos(t), 0, sp.sin(t)], [0, 1, 0], [-sp.sin(t), 0, sp.cos(t)]])


def exact_rz(t):
    return sp.Matrix([[sp.cos(t), -sp.sin(t), 0], [sp.sin(t), sp.cos(t), 0], [0, 0, 1]])


HUGE_TOL = 2.0  # >= 1 >= sigma: every matrix is singular, the case is decided by the sign alone


def test_euler_tie_between_sum_and_difference_goes_to_the_sum():
    """At cos b = 0 (proper XYX) or sin b = 0 (Tait-Bryan XYZ) the weights
    1 + cos b and 1 - cos b (1 +- sin b) of sum and difference are equal; the
    rule is 'sum when cos b >= 0' (sin b >= 0). Only a tol >= 1 makes such a
    matrix singular, and then the tie shows: sum fixed, middle 0 (pi/2)."""
    a, c = sp.pi / 3, sp.pi / 6
    R = np.array(exact_rx(a) * exact_ry(sp.pi / 2) * exact_rx(c), dtype=float)
    assert R[0, 0] == 0.0                                    # cos b = 0 exactly
    sol = euler_from_rotation(R, "XYX", tol=HUGE_TOL)
    assert sol.fixed == (("middle", 0.0), ("first + third", pytest.approx(math.pi / 2, abs=1e-15)))
    R = np.array(exact_rx(a) * exact_ry(0) * exact_rz(c), dtype=float)
    assert R[0, 2] == 0.0                                    # sin b = 0 exactly
    sol = euler_from_rotation(R, "XYZ", tol=HUGE_TOL)
    assert sol.fixed == (("middle", math.pi / 2), ("first + third", pytest.approx(math.pi / 2, abs=1e-15)))


def test_check_rotation_refuses_a_constant_sympy_cannot_evaluate():
    """f(1) (an undefined function at a number) has no free symbols but no value:
    R^T R - I has the entry f(1)^2 - 1, which sympy cannot show to vanish."""
    t = sp.Symbol("t", real=True)
    R = sp.diag(sp.Function("f")(1), 1, 1) * exact_rx(t)
    with pytest.raises(ValueError, match=r"^Expected R\^T R = I \(orthonormal\), got a matrix for which sympy "
                                         r"cannot show it\.$"):
        check_rotation(R)


def test_axis_angle_quarter_turn_with_a_huge_tol_is_not_the_identity():
    """cos theta = 0 exactly (a quarter turn about -x): with tol >= 1 it is singular,
    but not the theta = 0 case (that needs cos theta > 0); the axis is read from
    the antisymmetric part (the symmetric part is used for cos theta < 0 only)."""
    R = np.array(exact_rx(-sp.pi / 2), dtype=float)
    sol = axis_angle_from_rotation(R, tol=HUGE_TOL)
    assert sol.case == "theta=pi"
    assert sol.solutions == ((-1.0, 0.0, 0.0, math.pi), (1.0, 0.0, 0.0, math.pi))


def test_axis_angle_at_cos_theta_zero_reads_the_antisymmetric_part():
    """A quarter turn about r = (0.6, 0.8, 0) ([r]x + r r^T by hand) with a
    symmetric error of 1e-10 in R01 = R10: trace 1 (cos theta = 0), so the axis
    is (R32 - R23, R13 - R31, R21 - R12) / (2 sin theta), which the symmetric error
    leaves exact; the symmetric part would tilt it by ~1e-10."""
    R = np.array([[0.36, 0.48, 0.8], [0.48, 0.64, -0.6], [-0.8, 0.6, 0.0]])
    R[0, 1] += 1e-10
    R[1, 0] += 1e-10
    sol = axis_angle_from_rotation(R)
    assert sol.kind == "regular" and sol.theta == pytest.approx(math.pi / 2, abs=1e-15)
    np.testing.assert_allclose(sol.axis, [0.6, 0.8, 0.0], rtol=0, atol=1e-15)


def test_axis_angle_at_sin_theta_equal_to_tol_is_singular():
    """R_x(-(pi - s)) with s = 2^-30 (cos rounds to -1): sin theta = s exactly.
    At tol = s and above it is the theta = pi case, whose axis is the one of the
    symmetric part (largest component positive): +x; below, the regular axis
    follows the sign of the antisymmetric part: -x."""
    s = 2.0 ** -30
    R = np.array([[1.0, 0.0, 0.0], [0.0, -1.0, s], [0.0, -s, -1.0]])
    for tol in (s, 2 * s):
        sol = axis_angle_from_rotation(R, tol=tol)
        assert sol.case == "theta=pi" and sol.solutions == ((1.0, 0.0, 0.0, math.pi), (-1.0, 0.0, 0.0, math.pi))
    sol = axis_angle_from_rotation(R, tol=s / 2)
    assert sol.kind == "regular" and sol.axis == (-1.0, 0.0, 0.0)
    assert sol.theta == pytest.approx(math.pi - s, abs=1e-15)


def test_axis_angle_when_the_antisymmetric_part_is_orthogonal_to_the_axis():
    """R_x(pi) plus an antisymmetric error 1e-10 in R02 = -R20: the antisymmetric
    part (0, 2e-10, 0) is orthogonal to the axis x of the symmetric part, so it
    gives the axis no sign; the axis keeps the sign of the symmetric part, as
    scipy's rotation vector does (its matrix is R_x(pi)(I + S), S symmetric)."""
    R = np.array([[1.0, 0.0, 1e-10], [0.0, -1.0, 0.0], [-1e-10, 0.0, -1.0]])
    sol = axis_angle_from_rotation(R, tol=1e-12)
    assert sol.kind == "regular" and sol.axis == (1.0, 0.0, 0.0)
    np.testing.assert_allclose(np.array(sol.axis) * sol.theta, Rotation.from_matrix(R).as_rotvec(), atol=1e-9)


@pytest.mark.parametrize("r", [(1.0, 0.0, 0.0), (0.6, 0.8, 0.0), (2 / 3, 1 / 3, 2 / 3)], ids=["x", "xy", "xyz"])
def test_axis_angle_of_a_tiny_rotation_is_a_unit_vector(r):
    """theta = 1e-160 with tol = 0 is regular; |v|^2 ~ 4e-320 is subnormal, so |v|
    (and v / |v|) is off by ~6e-6: the axis is normalized once more."""
    R = Rotation.from_rotvec(1e-160 * np.array(r)).as_matrix()
    sol = axis_angle_from_rotation(R, tol=0)
    assert sol.kind == "regular"
    np.testing.assert_allclose(sol.axis, r, rtol=0, atol=1e-15)
