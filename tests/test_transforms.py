"""Tests of robotics1.transforms: round trips, symbolic identities, errors, the exam's wTc."""

import numpy as np
import pytest
import sympy as sp
from scipy.spatial.transform import Rotation

from robotics1.checks import assert_printed
from robotics1.rotations import CHECK_TOL, check_rotation, rot_x, rot_y, rot_z
from robotics1.transforms import (
    DEFAULT_TOL, check_transform, invert_transform, position_of, rotation_of, rotation_transform, transform_from,
    translation)


def _random_transforms(seed, n):
    rng = np.random.default_rng(seed)
    Rs = Rotation.random(n, random_state=seed).as_matrix()  # independent source of rotations
    return [transform_from(R, rng.uniform(-5, 5, 3)) for R in Rs]


@pytest.mark.parametrize("seed", range(3))
def test_inverse_round_trip_on_random_transforms(seed):
    for T in _random_transforms(seed, 200):
        Ti = invert_transform(T)
        np.testing.assert_allclose(T @ Ti, np.eye(4), atol=1e-12)
        np.testing.assert_allclose(Ti @ T, np.eye(4), atol=1e-12)
        np.testing.assert_allclose(Ti, np.linalg.inv(T), atol=1e-12)  # independent route
        np.testing.assert_allclose(invert_transform(Ti), T, atol=1e-12)


def test_split_and_rebuild():
    for T in _random_transforms(7, 50):
        R, p = rotation_of(T), position_of(T)
        assert R.shape == (3, 3) and p.shape == (3,)
        np.testing.assert_array_equal(transform_from(R, p), T)
        np.testing.assert_array_equal(check_transform(T), T)


def test_point_mapping_matches_scipy():
    rng = np.random.default_rng(3)
    rot = Rotation.random(20, random_state=3)
    for R, p, x in zip(rot.as_matrix(), rng.normal(size=(20, 3)), rng.normal(size=(20, 3))):
        T = transform_from(R, p)
        np.testing.assert_allclose((T @ np.append(x, 1))[:3], Rotation.from_matrix(R).apply(x) + p, atol=1e-12)


@pytest.mark.parametrize("axis, rot", [("x", rot_x), ("y", rot_y), ("z", rot_z)])
def test_rotation_transform_is_the_elementary_rotation(axis, rot):
    T = rotation_transform(axis, 0.7)
    np.testing.assert_array_equal(rotation_of(T), rot(0.7))
    np.testing.assert_array_equal(position_of(T), np.zeros(3))
    np.testing.assert_allclose(rotation_of(T), Rotation.from_euler(axis, 0.7).as_matrix(), atol=1e-15)
    q = sp.Symbol("q", real=True)
    assert sp.simplify(rotation_transform(axis.upper(), q)[:3, :3] - rot(q)) == sp.zeros(3, 3)


def test_translation_composes_by_adding():
    a, b = translation(1.0, 2.0, 3.0), translation(-0.5, 0.25, 4.0)
    np.testing.assert_allclose(a @ b, translation(0.5, 2.25, 7.0))
    np.testing.assert_array_equal(rotation_of(a), np.eye(3))


def test_symbolic_identities():
    q, t, d, x, y, z = sp.symbols("q t d x y z", real=True)
    T = rotation_transform("z", q) @ translation(d, 0, 0) @ rotation_transform("x", t) @ translation(x, y, z)
    assert isinstance(T, sp.MatrixBase)
    assert sp.simplify(T @ invert_transform(T) - sp.eye(4)) == sp.zeros(4, 4)
    assert sp.simplify(invert_transform(T) - T.inv()) == sp.zeros(4, 4)
    # Rotations about the same axis add up; translations along it commute with them.
    assert sp.simplify(rotation_transform("z", q) @ rotation_transform("z", t)
                       - rotation_transform("z", q + t)) == sp.zeros(4, 4)
    assert sp.simplify(rotation_transform("z", q) @ translation(0, 0, d)
                       - translation(0, 0, d) @ rotation_transform("z", q)) == sp.zeros(4, 4)
    # Exact values stay exact.
    assert rotation_transform("x", sp.pi) == sp.diag(1, -1, -1, 1)
    # check_transform accepts T and returns it; against the four factors typed out
    cq, sq, ct, st = sp.cos(q), sp.sin(q), sp.cos(t), sp.sin(t)
    by_hand = (sp.Matrix([[cq, -sq, 0, 0], [sq, cq, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
               * sp.Matrix([[1, 0, 0, d], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
               * sp.Matrix([[1, 0, 0, 0], [0, ct, -st, 0], [0, st, ct, 0], [0, 0, 0, 1]])
               * sp.Matrix([[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]]))
    assert sp.simplify(check_transform(T) - by_hand) == sp.zeros(4, 4)
    with pytest.raises(ValueError, match=r"Expected R\^T R = I"):  # a scaled block is refused
        check_transform(by_hand * sp.diag(1, 1, 2, 1))


def test_mixed_inputs_give_symbolic_exact_matrices():
    d = sp.Symbol("d")
    T = transform_from(np.eye(3, dtype=int), [d, 0, 1])
    assert isinstance(T, sp.MatrixBase)
    assert T[2, 3] == 1 and T[0, 0] == 1 and isinstance(T[0, 1], sp.Integer)
    assert position_of(T) == sp.Matrix([d, 0, 1])


@pytest.mark.parametrize("bad, match", [
    (np.eye(3), r"Expected T to be a 4x4 matrix, got shape \(3, 3\)"),
    ([[1, 0, 0, 0]], r"Expected T to be a 4x4 matrix, got shape \(1, 4\)"),
    (np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 1]]), r"last row .* \(0, 0, 0, 1\), got \(1, 0, 0, 1\)"),
    (np.diag([1.0, 2.0, 1.0, 1.0]), r"Expected R to be orthonormal \(max \|R\^T R - I\| <= 1e-09\), got .* = 3"),
    (np.diag([-1.0, 1.0, 1.0, 1.0]), r"Expected det R = \+1 \(a rotation\), got det R = -1 \(a reflection\)"),
    (np.full((4, 4), np.nan), r"finite real number"),
    (sp.diag(1, 1, sp.Symbol("a"), 1), r"Expected R\^T R = I \(orthonormal\)"),
])
def test_check_transform_errors(bad, match):
    with pytest.raises(ValueError, match=match):
        check_transform(bad)


def test_check_transform_tolerance_is_a_keyword():
    T = transform_from(np.round(rot_z(0.3), 4), [0, 0, 0])  # a matrix printed at 4 decimals
    with pytest.raises(ValueError, match="orthonormal"):
        check_transform(T)
    check_transform(T, tol=1e-3)
    for bad in (-1, float("nan"), float("inf"), "1e-3", None, sp.Symbol("t")):
        with pytest.raises(ValueError, match=r"Expected tol to be a finite real number >= 0, got "):
            check_transform(T, tol=bad)
    check_transform(np.eye(4), tol=0)


def _error(check, *args, **kwargs):
    try:
        check(*args, **kwargs)
    except ValueError as err:
        return str(err)
    return None


@pytest.mark.parametrize("tol", [1e-9, 1e-3])
def test_check_transform_checks_the_block_with_check_rotation(tol):
    """Accepts exactly the blocks check_rotation accepts, with its message."""
    rng = np.random.default_rng(41)
    a = sp.Symbol("a", real=True)
    blocks = [R for R in Rotation.random(20, random_state=41).as_matrix()]
    blocks += [np.round(R, 4) for R in blocks[:5]]  # typed at 4 decimals
    blocks += [R + rng.normal(scale=s, size=(3, 3)) for R, s in zip(blocks[:6], (1e-12, 1e-8, 1e-5, 1e-4, 1e-2, 1))]
    blocks += [-blocks[0], np.diag([1.0, 1.0, -1.0]), 2 * np.eye(3), np.zeros((3, 3)), np.eye(3) * (1 + 1e-10)]
    blocks += [rot_z(a) * rot_x(a), sp.diag(1, 1, a), sp.Matrix(rot_z(sp.pi / 3)), sp.Matrix(np.round(rot_z(0.3), 4))]
    seen = set()
    for R in blocks:
        T = transform_from(R, [1.0, -2.0, a] if isinstance(R, sp.MatrixBase) else [1.0, -2.0, 0.5])
        expected = _error(check_rotation, R, tol=tol)
        assert _error(check_transform, T, tol=tol) == expected
        seen.add(expected is None)
        if expected is None:
            assert check_transform(T, tol=tol) is not None
    assert seen == {True, False}
    assert DEFAULT_TOL == CHECK_TOL


def test_inverse_refuses_a_non_transform():
    with pytest.raises(ValueError, match="orthonormal"):
        invert_transform(np.diag([2.0, 1.0, 1.0, 1.0]))


def test_bad_builders():
    with pytest.raises(ValueError, match=r"Expected R to be a 3x3 matrix, got shape \(2, 2\)"):
        transform_from(np.eye(2), [0, 0, 0])
    with pytest.raises(ValueError, match=r"Expected p to hold 3 real numbers"):
        transform_from(np.eye(3), [0, 0])
    with pytest.raises(ValueError, match=r"Expected axis to be one of"):
        rotation_transform("w", 0.1)
    with pytest.raises(ValueError, match=r"Expected x to be a finite real number"):
        translation(float("inf"), 0, 0)


def test_exam_exercise2_final_pose():
    """T_theta @ wTc_in @ T_d @ T_phi with the exam's data, against the solution's 4 decimals."""
    h, r, d, theta, phi = 0.5, 0.1, 1.5, np.pi / 3, -np.pi / 2
    wTc_in = transform_from([[0, 0, 1], [1, 0, 0], [0, 1, 0]], [h / 2, 0, r])
    T_d = transform_from(rot_z(-d / r), [d, 0, 0])
    wTc = rotation_transform("z", theta) @ wTc_in @ T_d @ rotation_transform("z", phi)
    printed = [[0.5632, 0.6579, 0.5000, -1.1740],
               [-0.3251, -0.3798, 0.8660, 0.9665],
               [0.7597, -0.6503, 0, 0.1000],
               [0, 0, 0, 1]]
    assert_printed(wTc, printed, decimals=4, name="wTc")
    check_transform(wTc)
    # the same pose through sympy, exactly, then evaluated
    hs, rs, ds = sp.Rational(1, 2), sp.Rational(1, 10), sp.Rational(3, 2)
    Ts = (rotation_transform("z", sp.pi / 3)
          @ transform_from(sp.Matrix([[0, 0, 1], [1, 0, 0], [0, 1, 0]]), [hs / 2, 0, rs])
          @ transform_from(rot_z(-ds / rs), [ds, 0, 0]) @ rotation_transform("z", -sp.pi / 2))
    assert_printed(Ts, printed, decimals=4, name="wTc (sympy)")


def test_composition_with_at_mixes_numbers_and_symbols():
    d = sp.Symbol("d", real=True)
    for T in (translation(1.0, 0.0, 0.0) @ translation(d, 0, 0), translation(d, 0, 0) @ translation(1.0, 0.0, 0.0)):
        assert isinstance(T, sp.MatrixBase)
        assert sp.simplify(T[0, 3] - (d + 1)) == 0


def test_split_takes_nested_lists_and_names_T():
    T = [[0, 0, 1, 0.25], [1, 0, 0, 0], [0, 1, 0, 0.1], [0, 0, 0, 1]]   # the exam's wTc_in, typed as lists
    np.testing.assert_array_equal(rotation_of(T), [[0, 0, 1], [1, 0, 0], [0, 1, 0]])
    np.testing.assert_array_equal(position_of(T), [0.25, 0, 0.1])
    for split in (rotation_of, position_of):
        with pytest.raises(ValueError, match=r"^Expected T to be a 4x4 matrix, got shape \(3, 3\)\.$"):
            split(np.eye(3))


def test_check_transform_last_row_with_symbols():
    """Free symbols in the last row: accepted when it simplifies to (0, 0, 0, 1), refused
    with the entries printed otherwise."""
    a = sp.Symbol("a", real=True)
    T = sp.eye(4)
    T[3, 3] = sp.sin(a) ** 2 + sp.cos(a) ** 2
    assert check_transform(T) == T
    T = sp.eye(4)
    T[3, 2] = a
    with pytest.raises(ValueError, match=r"^Expected the last row of a homogeneous transform to be "
                                         r"\(0, 0, 0, 1\), got \(0, 0, a, 1\)\.$"):
        check_transform(T)


def test_check_transform_tol_zero_accepts_an_exact_transform():
    """|deviation| <= tol, so an exact (sympy, no symbols) transform passes even with tol=0."""
    T = rotation_transform("z", sp.pi / 2) @ translation(sp.Rational(1, 2), sp.sqrt(2), 0)
    assert check_transform(T, tol=0) == T
    T[3, 3] = 1 + sp.Rational(1, 10 ** 6)
    check_transform(T, tol=1e-6)
    with pytest.raises(ValueError, match=r"got \(0, 0, 0, 1000001/1000000\)"):
        check_transform(T, tol=1e-7)
