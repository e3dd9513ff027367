"""Tests of robotics1.workspace written against its surviving mutants (mutmut).

The expected values come from hand geometry: the rounded rectangle
[-1, 5] x [-1, 4] (corner radius 1) that a full turn of a unit link sweeps
around [0, 4] x [0, 3], quarter-turn workspaces whose vertices are generated
by phi = 0 (exact in floats), hand-built boundaries (a triangle, a U) for
slanted and non-convex pieces, and sympy integrals for Green's contributions.
Two private helpers (``_in_sweep``, ``_wrap_into``) are tested directly where
their contract only shows through the public methods at the rounding level.

``contains`` is also checked on grids through the heights of the vertices (a
ray through an arc's end point), on discs and half-discs of one arc starting
anywhere, and at the two float heights (one ulp apart) of an exact vertex.
"""

import math
import warnings

import numpy as np
import pytest
import sympy as sp

from workspace_shapes import boundary, polygon
from robotics1.workspace import (
    ANGLE_SLACK,
    Arc,
    Segment,
    _in_sweep,
    _wrap_into,
    rectangle_arc_workspace,
    sample_reachable,
)

#: Float results of exact geometry (cos, sin, sqrt of small numbers): a few ulps.
ATOL = 1e-12

S = math.sqrt(0.5)  # cos(pi/4) = sin(pi/4)

#: The exam's vertices for [0, 4] x [0, 3], L = 1, phi in [-pi/4, pi/2] (by hand).
EXAM_VERTICES = [(0, 1), (S, S), (S, -S), (4 + S, -S), (5, 0), (5, 3), (4, 4), (0, 4)]


def rounded_rectangle():
    """[0, 4] x [0, 3] swept by a unit link turning a full turn: the rectangle
    [-1, 5] x [-1, 4] with its corners rounded by unit quarter circles about
    (0, 0), (4, 0), (4, 3), (0, 3); perimeter 2 (6 + 5) - 8 + 2 pi = 14 + 2 pi."""
    return rectangle_arc_workspace((0, 4), (0, 3), 1.0, (0.0, 2 * np.pi))


# ------------------------------------------------------------- distance
@pytest.mark.parametrize("point, expected", [
    ((2.0, 1.5), 2.5),                   # centre: nearest are the long sides y = -1, y = 4
    ((-3.0, -1.0), math.sqrt(10) - 1),   # on the line of the bottom side, before its start: the arc about (0, 0)
    ((7.0, -1.0), math.sqrt(10) - 1),    # same line, past its end: the arc about (4, 0)
    ((3.0, -0.2), 0.8),                  # below (4, 0)'s level, left of it: the bottom side
    ((1.0, 0.0), 1.0),                   # minus the start (-1, 0) of the arc about (0, 0)
    ((0.0, 1.0), 1.0),                   # minus the end (0, -1) of that arc
], ids=["centre", "before-bottom-side", "after-bottom-side", "left-of-an-arc-centre", "minus-arc-start",
        "minus-arc-end"])
def test_distance_to_the_rounded_rectangle(point, expected):
    assert rounded_rectangle().distance(point)[0] == pytest.approx(expected, abs=ATOL)


def test_distance_to_a_slanted_side():
    # triangle (0, 1), (4, 1), (0, 5): hypotenuse x + y = 5
    T = polygon((0.0, 1.0), (4.0, 1.0), (0.0, 5.0))
    d = T.distance([[2.5, 2.0], [4.0, 4.0], [6.0, 1.0]])
    np.testing.assert_allclose(d, [0.5 / math.sqrt(2), 3 / math.sqrt(2), 2.0], atol=ATOL)


def test_distance_to_a_workspace_shrunk_to_a_point_without_warnings():
    # a zero rectangle and a zero angle span: the single point (1, 0), all pieces of length 0
    W = rectangle_arc_workspace((0, 0), (0, 0), 1.0, (0.0, 0.0), check_size=False)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        d = W.distance([[0.0, 0.0], [4.0, 4.0], [1.0, 0.0]])
    np.testing.assert_allclose(d, [1.0, 5.0, 0.0], atol=ATOL)


# ------------------------------------------------------------- contains
@pytest.mark.parametrize("point, tol, expected", [
    ((2.0, 0.0), 1e-9, True),    # at the height of the bottom arcs' ends (-1, 0) and (5, 0)
    ((2.0, 3.0), 1e-9, True),    # at the height of the top arcs' ends (-1, 3) and (5, 3)
    ((6.0, 0.0), 1e-9, False),
    ((-2.0, 3.0), 1e-9, False),  # left of the top-left arc's end (-1, 3)
    ((-2.0, 0.0), 1e-9, False),
    ((5.5, 1.5), 0.5, True),     # exactly tol away from the side x = 5
    ((5.5, 1.5), 0.25, False),
    ((5.0, 1.5), 0.0, True),     # on the side x = 5, no tolerance
], ids=["bottom-arc-ends-height", "top-arc-ends-height", "right-at-bottom-height", "left-at-top-height", "left-at-bottom-height",
        "tol-away", "beyond-tol", "on-side-tol-0"])
def test_contains_in_the_rounded_rectangle(point, tol, expected):
    assert rounded_rectangle().contains(point, tol=tol).tolist() == [expected]


def test_contains_on_a_grid_through_the_vertex_heights():
    # half-integer grid: rows at the heights y = 0, 3 of the arcs' ends; the exact
    # answer is: within 1 of the rectangle [0, 4] x [0, 3]
    g = np.mgrid[-2.5:7:0.5, -2.5:6:0.5].reshape(2, -1).T
    gap = np.hypot(g[:, 0] - np.clip(g[:, 0], 0, 4), g[:, 1] - np.clip(g[:, 1], 0, 3))
    assert np.array_equal(rounded_rectangle().contains(g), gap <= 1)


@pytest.mark.parametrize("point, expected", [
    ((0.5, 0.0), False),   # left of the concave arc's end (1, 0), at the height of the bottom side
    ((-1.0, 1.0), False),  # left of its other end (0, 1)
    ((2.0, 1.0), True),
    ((6.0, 3.0), False),   # right of the convex arc's start (5, 3)
    ((2.0, 0.5), True),
], ids=["left-of-concave-arc-end", "left-of-concave-arc-start", "inside-at-its-start-height", "right-of-convex-arc",
        "inside"])
def test_contains_in_a_quarter_turn_at_vertex_heights(point, expected):
    # [0, 4] x [0, 3] swept over phi in [0, pi/2]: a concave arc about (0, 0) from (0, 1) to (1, 0)
    assert quarter_turn().contains(point).tolist() == [expected]


@pytest.mark.parametrize("y", [0.7071067811865475, 0.7071067811865476, -0.7071067811865475, -0.7071067811865476])
def test_contains_at_both_float_heights_of_an_exact_vertex(y):
    # the exam's instance: the vertices (sqrt(2)/2, +-sqrt(2)/2) are floats one ulp apart as
    # an arc's end and as the next segment's start; left of x = sqrt(2)/2 is outside, right of x = 5 too
    W = rectangle_arc_workspace((0, 4), (0, 3), 1, (-sp.pi / 4, sp.pi / 2))
    assert W.contains([[-1.0, y], [2.0, y], [6.0, y]]).tolist() == [False, True, False]


#: Centre and radius of the hand-built discs (radius != 1: r and r^2 differ).
C, RADIUS = (1.0, -1.0), 2.0


def grid_through(*heights):
    """A 0.25 grid around the disc plus rows at the given heights (those of
    arc ends, where a ray passes through a vertex)."""
    g = np.mgrid[-2:4.01:0.25, -4:2.01:0.25].reshape(2, -1).T
    rows = [np.column_stack([np.arange(-2, 4.01, 0.25), np.full(25, y)]) for y in heights]
    return np.vstack([g, *rows])


def in_disc(P):
    return np.hypot(P[:, 0] - C[0], P[:, 1] - C[1]) <= RADIUS + ATOL


@pytest.mark.parametrize("clockwise", [False, True], ids=["ccw", "cw"])
@pytest.mark.parametrize("t0", [-9.0, -3.0, -1.9, 0.0, 1.2, 2.0, 7.0])  # 1.2, -1.9: just before a top / bottom
def test_contains_in_a_disc_of_one_arc_starting_anywhere(t0, clockwise):
    # one full turn from t0: the ray crosses the circle's top and bottom inside the sweep
    arc = Arc(C, RADIUS, t0, t0 + 2 * np.pi)
    disc = boundary(arc.reversed() if clockwise else arc)
    P = grid_through(arc.start[1])
    assert np.array_equal(disc.contains(P), in_disc(P))


@pytest.mark.parametrize("turns", [-2, 0, 3])
@pytest.mark.parametrize("half", ["upper", "lower"])
def test_contains_in_a_half_disc(half, turns):
    # the arc over the top (or bottom) of the circle, angles shifted by whole turns, closed by its diameter
    t0 = (0.0 if half == "upper" else np.pi) + 2 * np.pi * turns
    arc = Arc(C, RADIUS, t0, t0 + np.pi)
    D = boundary(arc, Segment(arc.end, arc.start))
    P = grid_through(arc.start[1], arc.end[1])
    side = P[:, 1] - C[1] if half == "upper" else C[1] - P[:, 1]
    assert np.array_equal(D.contains(P), in_disc(P) & (side >= -ATOL))


def test_contains_in_a_rounded_rectangle_of_radius_one_half():
    W = rectangle_arc_workspace((0, 4), (0, 3), 0.5, (0.0, 2 * np.pi))
    g = np.mgrid[-1:5.01:0.125, -1:4.01:0.125].reshape(2, -1).T
    gap = np.hypot(g[:, 0] - np.clip(g[:, 0], 0, 4), g[:, 1] - np.clip(g[:, 1], 0, 3))
    assert np.array_equal(W.contains(g), gap <= 0.5 + ATOL)


@pytest.mark.parametrize("point, expected", [
    ((-2.0, 0.0), False),   # through the arc's start = end point (1, 0) and through (-1, 0)
    ((0.0, 0.0), True),
    ((-2.0, 1.0), False),   # touching the top
    ((-2.0, -1.0), False),  # touching the bottom
    ((0.1, 0.99), True),
    ((0.1, -0.99), True),
], ids=["through-the-ends", "centre", "tangent-top", "tangent-bottom", "near-top", "near-bottom"])
def test_contains_in_a_disc_of_one_full_turn_arc(point, expected):
    disc = boundary(Arc((0.0, 0.0), 1.0, 0.0, 2 * np.pi))
    assert disc.contains(point).tolist() == [expected]


@pytest.mark.parametrize("point, expected", [
    ((2.5, 2.0), True), ((1.0, 3.5), True), ((3.5, 3.0), False), ((2.0, 3.5), False),
], ids=["inside-low", "inside-high", "outside-right", "outside-above-the-slant"])
def test_contains_with_a_slanted_side(point, expected):
    T = polygon((0.0, 1.0), (4.0, 1.0), (0.0, 5.0))  # hypotenuse x + y = 5
    assert T.contains(point).tolist() == [expected]


@pytest.mark.parametrize("point, expected", [
    ((0.5, 2.0), True),     # left arm: the ray crosses x = 1, 2, 3
    ((-1.0, 2.0), False),   # left of the U: crosses x = 0, 1, 2, 3
    ((1.5, 2.0), False),    # in the gap: crosses x = 2, 3
    ((1.5, 0.5), True),     # the bottom bar
], ids=["three-crossings", "four-crossings", "gap", "bar"])
def test_contains_in_a_u_shape(point, expected):
    U = polygon((0.0, 0.0), (3.0, 0.0), (3.0, 3.0), (2.0, 3.0), (2.0, 1.0), (1.0, 1.0), (1.0, 3.0), (0.0, 3.0))
    assert U.contains(point).tolist() == [expected]


# ------------------------------------------------------- polyline, sample
#: The rounded rectangle's pieces, counter-clockwise from its first vertex
#: (-1, 0), each as (start, middle, end): arc about (0, 0), bottom side, arc
#: about (4, 0), right side, arc about (4, 3), top side, arc about (0, 3), left side.
ROUNDED_PIECES = [
    [(-1, 0), (-S, -S), (0, -1)],
    [(0, -1), (2, -1), (4, -1)],
    [(4, -1), (4 + S, -S), (5, 0)],
    [(5, 0), (5, 1.5), (5, 3)],
    [(5, 3), (4 + S, 3 + S), (4, 4)],
    [(4, 4), (2, 4), (0, 4)],
    [(0, 4), (-S, 3 + S), (-1, 3)],
    [(-1, 3), (-1, 1.5), (-1, 0)],
]


def test_polyline_of_the_rounded_rectangle():
    W = rounded_rectangle()
    # three points per arc (start, middle; the end is the next piece's start), one per side, then closed
    expected = []
    for i, (start, middle, _) in enumerate(ROUNDED_PIECES):
        expected += [start, middle] if i % 2 == 0 else [start]
    expected.append(ROUNDED_PIECES[0][0])
    np.testing.assert_allclose(W.polyline(3), expected, atol=ATOL)
    # the default: 60 points per arc (59 kept), 1 per side, the closing point
    default = W.polyline()
    assert default.shape == (4 * 59 + 4 + 1, 2)
    np.testing.assert_array_equal(default[0], default[-1])


def test_sample_of_the_rounded_rectangle():
    W = rounded_rectangle()
    np.testing.assert_allclose(W.sample(3), [p for piece in ROUNDED_PIECES for p in piece], atol=ATOL)
    assert W.sample().shape == (8 * 20, 2)  # default: 20 per piece


def test_piece_points_are_floats_from_exact_data():
    seg = Segment((sp.Integer(0), sp.Rational(1, 2)), (sp.Integer(2), sp.Integer(1)))
    pts = seg.points(3)
    assert pts.dtype == float
    np.testing.assert_allclose(pts, [(0, 0.5), (1, 0.75), (2, 1)], atol=ATOL)
    arc = Arc((sp.Integer(1), sp.Integer(2)), sp.Integer(2), sp.Integer(0), sp.pi / 2)
    pts = arc.points(3)
    assert pts.dtype == float
    r = math.sqrt(2)
    np.testing.assert_allclose(pts, [(3, 2), (1 + r, 2 + r), (1, 4)], atol=ATOL)


# ------------------------------------------------------ exact arcs (sympy)
X, Y, R = sp.symbols("X Y R", real=True)


def exact(value, expected) -> bool:
    """Equal to ``expected`` and free of floats (no numeric shortcut taken)."""
    value = sp.sympify(value)
    return not value.atoms(sp.Float) and sp.simplify(value - expected) == 0


@pytest.mark.parametrize("center, radius, angle, expected", [
    ((X, 0), 1, 1, (X + sp.cos(1), sp.sin(1))),
    ((0, 0), R, 1, (R * sp.cos(1), R * sp.sin(1))),
    ((0, 0), 2, sp.pi / 3, (1, sp.sqrt(3))),
], ids=["symbolic-centre", "symbolic-radius", "exact-angle"])
def test_arc_end_point_is_exact_when_any_datum_is_symbolic(center, radius, angle, expected):
    end = Arc(center, radius, 0, angle).end
    assert exact(end[0], expected[0]) and exact(end[1], expected[1])


@pytest.mark.parametrize("center, radius, t0, t1", [
    ((X, 0), 1, 0, 1), ((0, Y), 1, 0, 1), ((1, 2), R, 0, 1), ((1, 2), 1, sp.pi / 3, 0), ((1, 2), 1, 0, sp.pi / 3),
], ids=["symbolic-cx", "symbolic-cy", "symbolic-radius", "exact-start-angle", "exact-end-angle"])
def test_arc_green_is_exact_when_any_datum_is_symbolic(center, radius, t0, t1):
    # 1/2 * integral of (x dy - y dx) along x = cx + r cos t, y = cy + r sin t
    t = sp.Symbol("t", real=True)
    x, y = center[0] + radius * sp.cos(t), center[1] + radius * sp.sin(t)
    expected = sp.integrate((x * sp.diff(y, t) - y * sp.diff(x, t)) / 2, (t, t0, t1))
    assert exact(Arc(center, radius, t0, t1).green(), expected)


# --------------------------------------------------------- sample_reachable
def test_sample_reachable_default_seed_is_zero():
    q, p = sample_reachable(lambda qq: (qq[0], qq[1]), [(0, 1), (2, 3)], 4)
    expected = np.random.default_rng(0).uniform([0, 2], [1, 3], size=(4, 2))
    np.testing.assert_array_equal(q, expected)
    np.testing.assert_array_equal(p, expected)


def test_sample_reachable_keeps_x_y_of_a_longer_position():
    q, p = sample_reachable(lambda qq: (qq[0], 2 * qq[0], 7.0), [(0, 1)], 5, seed=2)
    np.testing.assert_array_equal(p, np.column_stack([q[:, 0], 2 * q[:, 0]]))


def test_sample_reachable_messages_in_full():
    with pytest.raises(ValueError, match=r"^Expected at least one joint range, got none\.$"):
        sample_reachable(lambda qq: qq, [], 3)
    with pytest.raises(ValueError, match=r"^Expected range 2 to be a number \(not a free symbol\), got a\.$"):
        sample_reachable(lambda qq: qq, [(0, 1), (0, sp.Symbol("a"))], 3)


# ------------------------------------------------------------- preimage
def quarter_turn(a0=0.0):
    """[0, 4] x [0, 3] swept by a unit link over [a0, a0 + pi/2]; with a0 = 0
    (mod 2 pi) the vertices (1, 0), (5, 0), (5, 3) are generated by phi = 0,
    exactly in floats, from the rectangle corners (0, 0), (4, 0), (4, 3)."""
    return rectangle_arc_workspace((0, 4), (0, 3), 1.0, (a0, a0 + np.pi / 2))


@pytest.mark.parametrize("point, expected", [
    ((1.0, 0.0), (0.0, 0.0, 0.0)),
    ((5.0, 0.0), (4.0, 0.0, 0.0)),
    ((5.0, 3.0), (4.0, 3.0, 0.0)),
    ((math.cos(math.pi / 2), 1.0), (0.0, 0.0, math.pi / 2)),  # (0, 1) as floats give it, from phi = pi/2
], ids=["u-at-x_m", "u-at-x_M", "v-at-y_M", "phi-at-phi_M"])
def test_preimage_of_vertices_with_tol_zero(point, expected):
    np.testing.assert_allclose(quarter_turn().preimage(point, tol=0.0), [expected], atol=ATOL)


def test_preimage_on_a_concave_arc_found_after_an_out_of_range_corner():
    # phi in [pi/2, pi]: about (4, 0) the boundary is the concave arc from (4, 1) to (3, 0);
    # its point at 3 pi/4 comes only from (4, 0) (seen from (0, 0) it lies at 0.21 rad, out of range)
    W = rectangle_arc_workspace((0, 4), (0, 3), 1.0, (np.pi / 2, np.pi))
    P = (4 + math.cos(3 * math.pi / 4), math.sin(3 * math.pi / 4))
    np.testing.assert_allclose(W.preimage(P), [(4.0, 0.0, 3 * math.pi / 4)], atol=ATOL)


def test_preimage_with_an_angle_range_six_turns_up():
    # the same quarter turn, given as [12 pi, 12 pi + pi/2]: the arc about (4, 3)
    a0 = 12 * np.pi
    P = (4 + S, 3 + S)
    np.testing.assert_allclose(quarter_turn(a0).preimage(P), [(4.0, 3.0, a0 + np.pi / 4)], atol=ATOL)


# ------------------------------------------------------------- resample
def test_resample_the_rounded_rectangle_by_arc_length():
    W = rounded_rectangle()
    # s = 0, P/4, P/2, 3P/4 with P = 14 + 2 pi: from (-1, 0), an arc pi/2, then 3.5 along the
    # bottom; P/2 = 7 + pi is the vertex (5, 3); then an arc pi/2 and 3.5 along the top
    np.testing.assert_allclose(W.resample(4), [(-1, 0), (3.5, -1), (5, 3), (0.5, 4)], atol=ATOL)
    np.testing.assert_allclose(W.resample(1), [(-1, 0)], atol=ATOL)


def test_resample_a_workspace_shrunk_to_a_point():
    W = rectangle_arc_workspace((0, 0), (0, 0), 1.0, (0.0, 0.0), check_size=False)  # the point (1, 0)
    np.testing.assert_array_equal(W.resample(3), [(1.0, 0.0)] * 3)


# ---------------------------------------------------------- private helpers
def test_in_sweep_includes_both_ends_and_the_slack():
    ang = np.array([0.0, 0.5, 1.0, 1.0 + ANGLE_SLACK, 1.5, -0.5])
    expected = [True, True, True, True, False, False]
    assert _in_sweep(ang, 0.0, 1.0).tolist() == expected
    assert _in_sweep(ang, 1.0, 0.0).tolist() == expected  # clockwise: the same set


@pytest.mark.parametrize("phi, a0, a1, tol, expected", [
    (-1e-10, 0.0, 1.0, 1e-9, 0.0),              # just below the range, within tol: clamped onto a0
    (0.5 + 6 * math.pi, 0.0, 1.0, 0.0, 0.5),    # three turns down
    (10.5 - 4 * math.pi, 10.0, 11.0, 0.0, 10.5),  # two turns up, range away from 0
    (106.81415022205296, 0.0, 2 * math.pi, 0.0, 2 * math.pi),  # 17 turns minus one ulp: phi/2pi rounds to 17
    (2.0, 3.0, 4.0, 0.0, None),
], ids=["within-tol-below", "three-turns", "range-away-from-zero", "floor-rounds-up", "out-of-range"])
def test_wrap_into(phi, a0, a1, tol, expected):
    got = _wrap_into(phi, a0, a1, tol)
    if expected is None:
        assert got is None
    else:
        assert got == pytest.approx(expected, abs=1e-12) and a0 <= got <= a1


# ------------------------------------------------------- subs, point messages
def test_subs_of_the_symbolic_exam_instance():
    L, x_m, x_M, y_m, y_M = sp.symbols("L x_m x_M y_m y_M", positive=True)
    W = rectangle_arc_workspace((x_m, x_M), (y_m, y_M), L, (-sp.pi / 4, sp.pi / 2))
    F = W.subs({x_m: 0, x_M: 4, y_m: 0, y_M: 3, L: 1})
    # the exam's vertices for [0, 4] x [0, 3], L = 1
    np.testing.assert_allclose(F.vertices, EXAM_VERTICES, atol=ATOL)
    assert (F.x_range, F.y_range, F.radius) == ((0.0, 4.0), (0.0, 3.0), 1.0)


@pytest.mark.parametrize("points, message", [
    ([[1.0, 2.0], [3.0]], r"^Expected points as an array of shape \(m, 2\) or \(2,\), got \[\[1\.0, 2\.0\], \[3\.0\]\]\.$"),
    ("ab", r"^Expected points with real coordinates, got 'ab' \(dtype <U2\)\.$"),
    ([sp.Symbol("x"), 1.0], r"^Expected points with real coordinates, got \[x, 1\.0\]\.$"),
    ([1.0, 2.0, 3.0], r"^Expected points of shape \(m, 2\) or \(2,\), got shape \(3,\)\.$"),
    ([[0.0, 1.0], [2.0, -np.inf]], r"^Expected points with finite coordinates, got \(2\.0, -inf\)\.$"),
], ids=["ragged", "strings", "free-symbol", "three-coordinates", "first-non-finite-point"])
def test_point_messages_show_the_points(points, message):
    with pytest.raises(ValueError, match=message):
        quarter_turn().contains(points)


# ------------------------------------------------------- angle ranges far from 0


@pytest.mark.parametrize("exact", [True, False], ids=["exact", "float"])
@pytest.mark.parametrize("turns", [-40, -16, 25])
def test_a_range_shifted_by_whole_turns_gives_the_same_boundary(turns, exact):
    pi = sp.pi if exact else np.pi
    a0, a1 = -pi / 4 + 2 * turns * pi, pi / 2 + 2 * turns * pi
    W = rectangle_arc_workspace((0, 4), (0, 3), 1, (a0, a1))
    np.testing.assert_allclose(np.array(W.vertices, dtype=float), EXAM_VERTICES, atol=1e-9)
    # every arc is swept by an angle of the range, and the area is the exam's 37/2 + 2 sqrt(2) + pi/4
    for p in W.pieces:
        if p.kind == "arc":
            for t in (p.start_angle, p.end_angle):
                assert float(a0) - 1e-9 <= float(t) <= float(a1) + 1e-9
    assert float(W.area) == pytest.approx(18.5 + 2 * math.sqrt(2) + math.pi / 4, abs=1e-9)


# ---------------------------------------------- ties on the unit circle (by hand)
SR = 0.8 * S  # r cos(pi/4) for r = 0.8


@pytest.mark.parametrize("angles, vertices, kinds", [
    # cos(-pi/4) = cos(pi/4): the end at -pi/4 dominates the one at pi/4 (lower-left) and
    # vice versa at the top-left; the corners on the right are arcs about (4, 1), (4, 4)
    ((-np.pi / 4, np.pi / 4), [(SR, 1 - SR), (4 + SR, 1 - SR), (4.8, 1), (4.8, 4), (4 + SR, 4 + SR), (SR, 4 + SR)],
     ["segment", "arc", "segment", "arc", "segment", "segment"]),
    # sin(0) = sin(pi): the bottom side is one segment from (-0.8, 1) to (4.8, 1)
    ((0.0, np.pi), [(-0.8, 1), (4.8, 1), (4.8, 4), (4, 4.8), (0, 4.8), (-0.8, 4)],
     ["segment", "segment", "arc", "segment", "arc", "segment"]),
], ids=["equal-cosines", "equal-sines"])
def test_ends_tied_on_the_unit_circle_make_no_extra_vertices(angles, vertices, kinds):
    W = rectangle_arc_workspace((0, 4), (1, 4), 0.8, angles)
    np.testing.assert_allclose(np.array(W.vertices, dtype=float), vertices, atol=ATOL)
    assert [p.kind for p in W.pieces] == kinds


# ------------------------------------------------- rectangle_arc_workspace's checks
def test_ranges_that_are_not_pairs_message():
    with pytest.raises(ValueError, match=r"^Expected \(low, high\) pairs for the ranges, got \(0,\), \(0, 3\), "
                                         r"\(0, 1\)\.$"):
        rectangle_arc_workspace((0,), (0, 3), 1, (0, 1))


@pytest.mark.parametrize("angles, message", [((sp.Symbol("t"), 1), "phi_m = t"), ((0, sp.Symbol("t")), "phi_M = t")])
def test_symbolic_angle_limits_message(angles, message):
    with pytest.raises(ValueError, match=rf"^Expected numeric \(exact or float\) angle limits, got {message}\.$"):
        rectangle_arc_workspace((0, 4), (0, 3), 1, angles)


def test_span_of_two_pi_plus_the_slack_is_a_full_turn():
    # [0, 4] x [0, 3] grown by a unit disc: 12 + 2 (4 + 3) + pi
    W = rectangle_arc_workspace((0.0, 4.0), (0.0, 3.0), 1.0, (0.0, 2 * math.pi + ANGLE_SLACK))
    assert W.area == pytest.approx(26 + math.pi, abs=1e-9)


def test_span_beyond_two_pi_is_rejected():
    with pytest.raises(ValueError, match=r"Expected 0 <= phi_M - phi_m <= 2\*pi"):
        rectangle_arc_workspace((0.0, 9.0), (0.0, 9.0), 1.0, (0.0, 2 * math.pi + 0.5))


def test_rectangle_just_taller_than_the_arcs_extent():
    # the exam's arc (phi in [-pi/4, pi/2]) is 1 + sqrt(2)/2 = 1.707 tall: a height of 1.8 L suffices;
    # area d1 d2 + L (d1 + (1 + sqrt(2)/2) d2) + L^2 (pi/4 - 1/2), d1 = 1.8 (y), d2 = 4 (x), L = 1
    W = rectangle_arc_workspace((0.0, 4.0), (0.0, 1.8), 1.0, (-math.pi / 4, math.pi / 2))
    expected = 1.8 * 4 + (1.8 + (1 + math.sqrt(2) / 2) * 4) + (math.pi / 4 - 0.5)
    assert W.area == pytest.approx(expected, abs=1e-9)


def test_square_just_larger_than_a_quarter_arc():
    # [0, a]^2 swept by the unit quarter arc phi in [0, pi/2] (a 1 x 1 box): the square [0, a + 1]^2
    # less the quarter disc at (0, 0) and the corner [a, a + 1]^2 outside the quarter disc at (a, a):
    # (a + 1)^2 - pi/4 - (1 - pi/4) = a^2 + 2 a
    a = 1.5
    W = rectangle_arc_workspace((0.0, a), (0.0, a), 1.0, (0.0, math.pi / 2))
    assert W.area == pytest.approx(a * a + 2 * a, abs=1e-9)


def test_critical_angles_of_the_exam_range_are_exact():
    # [-pi/4, pi/2]: its ends, the multiple 0 of pi/2, and pi/4 (the cosine of -pi/4)
    W = rectangle_arc_workspace((0, 4), (0, 3), 1, (-sp.pi / 4, sp.pi / 2))
    assert W.critical_angles == (-sp.pi / 4, 0, sp.pi / 4, sp.pi / 2)
    assert all(isinstance(c, sp.Basic) for c in W.critical_angles)
