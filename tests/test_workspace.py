"""Tests of robotics1.workspace: exact rectangle-plus-arc workspace boundaries."""

import numpy as np
import pytest
import sympy as sp

from robotics1.dh import DHChain
from robotics1.workspace import Arc, Segment, rectangle_arc_workspace, sample_reachable

L = sp.Symbol("L", positive=True)
Q1m, Q1M, Q2m, Q2M = sp.symbols("q_1m q_1M q_2m q_2M", real=True)


def brute_reachable(P, xr, yr, r, ar, m=1500):
    """Independent reachability test: a dense grid of arc angles."""
    ok = np.zeros(len(P), bool)
    for f in np.linspace(ar[0], ar[1], m):
        u, v = P[:, 0] - r * np.cos(f), P[:, 1] - r * np.sin(f)
        ok |= (u >= xr[0]) & (u <= xr[1]) & (v >= yr[0]) & (v <= yr[1])
    return ok


def shoelace_with_segments(W):
    """Area, independently of Arc.green: polygon of the vertices plus or minus
    each arc's circular segment (convex arcs add, concave ones subtract)."""
    V = [sp.Matrix(v) for v in W.vertices]
    area = sum((V[i][0] * V[(i + 1) % len(V)][1] - V[(i + 1) % len(V)][0] * V[i][1]) for i in range(len(V))) / 2
    for p in W.pieces:
        if p.kind == "arc":
            sweep = p.end_angle - p.start_angle
            area += sp.sign(sweep) * p.radius ** 2 * (sp.Abs(sweep) - sp.sin(sp.Abs(sweep))) / 2
    return area


def test_exam_instance_symbolic_boundary():
    W = rectangle_arc_workspace((Q2m, Q2M), (Q1m, Q1M), L, (-sp.pi / 4, sp.pi / 2))
    s = sp.sqrt(2) * L / 2
    expected_vertices = [(Q2m, Q1m + L), (Q2m + s, Q1m + s), (Q2m + s, Q1m - s), (Q2M + s, Q1m - s),
                         (Q2M + L, Q1m), (Q2M + L, Q1M), (Q2M, Q1M + L), (Q2m, Q1M + L)]
    assert len(W.vertices) == len(expected_vertices)
    for got, want in zip(W.vertices, expected_vertices):
        assert sp.simplify(sp.Matrix(got) - sp.Matrix(want)) == sp.zeros(2, 1)
    kinds = [p.kind for p in W.pieces]
    assert kinds == ["arc", "segment", "segment", "arc", "segment", "arc", "segment", "segment"]
    cut = W.pieces[0]
    assert cut.center == (Q2m, Q1m) and cut.start_angle == sp.pi / 2 and cut.end_angle == sp.pi / 4
    d1, d2 = Q1M - Q1m, Q2M - Q2m
    area = d1 * d2 + L * (d1 + (1 + sp.sqrt(2) / 2) * d2) + L ** 2 * (sp.pi / 4 - sp.Rational(1, 2))
    assert sp.simplify(W.area - area) == 0
    assert sp.simplify(shoelace_with_segments(W) - area) == 0


def test_pieces_join_and_close():
    W = rectangle_arc_workspace((0, 4), (1, 4), 1.0, (-3.0, 1.0)).evalf()
    for a, b in zip(W.pieces, W.pieces[1:] + W.pieces[:1]):
        np.testing.assert_allclose(a.end, b.start, atol=1e-12)


@pytest.mark.parametrize("seed", range(12))
def test_random_ranges_against_brute_force(seed):
    rng = np.random.default_rng(seed)
    a0 = rng.uniform(-2 * np.pi, 2 * np.pi)
    span = [0.0, 2 * np.pi][seed] if seed < 2 else rng.uniform(0, 2 * np.pi)
    r = rng.uniform(0.3, 1.5)
    xr, yr = (0.0, rng.uniform(2.1 * r, 5)), (1.0, 1.0 + rng.uniform(2.1 * r, 5))
    W = rectangle_arc_workspace(xr, yr, r, (a0, a0 + span))
    P = np.column_stack([rng.uniform(-2, 7, 6000), rng.uniform(-1, 8, 6000)])
    far = W.distance(P) > 3e-3  # the brute-force angle grid is good to about r * 2e-3
    assert np.array_equal(W.contains(P)[far], brute_reachable(P, xr, yr, r, (a0, a0 + span))[far])
    g = np.mgrid[-2:7:0.025, -1:8:0.025].reshape(2, -1).T
    estimate = brute_reachable(g, xr, yr, r, (a0, a0 + span), 400).sum() * 0.025 ** 2
    assert abs(estimate - W.area) < 0.02 * W.area
    assert abs(float(shoelace_with_segments(W)) - W.area) < 1e-9


def test_samples_inside_and_boundary_tight_through_the_dh_chain():
    # The exam's PPR robot: p = (q2 - L sin q3, q1 + L cos q3), last link at phi = q3 + pi/2.
    Lv = 0.5
    table = [(-sp.pi / 2, 0, 0, 0, "P"), (-sp.pi / 2, 0, 0, -sp.pi / 2, "P"), (0, Lv, 0, 0, "R")]
    wT0 = [[0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 0], [0, 0, 0, 1]]
    chain = DHChain(table, base=wT0)
    q1r, q2r, q3r = (0.0, 1.5), (-1.0, 1.0), (-3 * np.pi / 4, 0.0)
    W = rectangle_arc_workspace(q2r, q1r, Lv, (q3r[0] + np.pi / 2, q3r[1] + np.pi / 2))
    q, pts = sample_reachable(lambda qq: chain.fk(qq)[:2, 3], [q1r, q2r, q3r], 3000, seed=7)
    assert W.contains(pts, tol=1e-9).all()
    B = W.sample(15)
    pre = W.preimage(B)
    for (u, v, phi), b in zip(pre, B):
        qq = (v, u, phi - np.pi / 2)
        assert q1r[0] <= qq[0] <= q1r[1] and q2r[0] <= qq[1] <= q2r[1] and q3r[0] - 1e-12 <= qq[2] <= q3r[1] + 1e-12
        np.testing.assert_allclose(chain.fk(qq)[:2, 3], b, atol=1e-9)
    # Points pushed outwards do not belong.
    outward = np.array([[W.x_range[0] + 0.1, W.y_range[0] + 0.1], [3.0, 0.0], [0.0, 3.0]])
    assert not W.contains(outward).any()


def test_arc_and_segment_green():
    seg = Segment((0.0, 0.0), (1.0, 0.0))
    assert seg.green() == 0.0
    full = Arc((2.0, 3.0), 1.5, 0.0, 2 * np.pi)
    assert np.isclose(full.green(), np.pi * 1.5 ** 2)
    assert np.isclose(full.reversed().green(), -np.pi * 1.5 ** 2)


def test_preimage_rejects_unreachable():
    W = rectangle_arc_workspace((0, 3), (0, 3), 1.0, (0.0, np.pi / 2))
    with pytest.raises(ValueError, match="Expected a reachable boundary point"):
        W.preimage([[10.0, 10.0]])


def test_bad_input():
    with pytest.raises(ValueError, match="Expected 0 <= phi_M - phi_m <= 2\\*pi"):
        rectangle_arc_workspace((0, 3), (0, 3), 1.0, (1.0, 0.0))
    with pytest.raises(ValueError, match="Expected x_range to be \\(low, high\\) with low <= high"):
        rectangle_arc_workspace((3, 0), (0, 3), 1.0, (0.0, 1.0), check_size=False)
    with pytest.raises(ValueError, match="Expected the y range to be longer"):
        rectangle_arc_workspace((Q2m, Q2m + 3 * L), (Q1m, Q1m + L), L, (-sp.pi / 4, sp.pi / 2))
    with pytest.raises(ValueError, match="Expected radius to be positive"):
        rectangle_arc_workspace((0, 3), (0, 3), -1.0, (0.0, 1.0))
    with pytest.raises(ValueError, match="Expected the x range to be longer"):
        rectangle_arc_workspace((0, 0.5), (0, 3), 1.0, (0.0, np.pi))
    with pytest.raises(ValueError, match="Expected points of shape"):
        rectangle_arc_workspace((0, 3), (0, 3), 1.0, (0.0, 1.0)).contains([1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="Expected range 1 to be \\(low, high\\) with low <= high"):
        sample_reachable(lambda q: q, [(1, 0)], 3)
    with pytest.raises(ValueError, match="Expected n to be a whole number >= 1"):
        sample_reachable(lambda q: q, [(0, 1)], 0)


def test_perimeter_and_resample():
    W = rectangle_arc_workspace((0, 2), (0, 2), 0.5, (0.0, 2 * np.pi))  # a rounded square
    assert np.isclose(W.perimeter, 8 + np.pi)
    assert np.isclose(W.area, 4 + 4 * 2 * 0.5 + np.pi * 0.25)
    P = W.resample(50)
    assert P.shape == (50, 2)
    assert W.distance(P).max() < 1e-12
    steps = np.linalg.norm(np.diff(np.vstack([P, P[:1]]), axis=0), axis=1)
    assert steps.max() <= W.perimeter / 50 + 1e-12


# ------------------------------------------------ input validation (review findings)
@pytest.mark.parametrize("points", [[[np.nan, 0.0]], [[0.0, np.inf]], [1.0, -np.inf]])
def test_points_must_be_finite(points):
    W = rectangle_arc_workspace((0, 3), (0, 3), 1.0, (0.0, 1.0))
    for method in (W.contains, W.distance, W.preimage):
        with pytest.raises(ValueError, match="Expected points with finite coordinates, got"):
            method(points)


@pytest.mark.parametrize("points", [[["a", 1.0]], "ab", [None, 1.0], [True, False], [1 + 1j, 2.0],
                                    [sp.Symbol("x"), 1.0], [sp.I, 1.0]])
def test_points_must_be_real(points):
    W = rectangle_arc_workspace((0, 3), (0, 3), 1.0, (0.0, 1.0))
    with pytest.raises(ValueError, match="Expected points with real coordinates, got"):
        W.contains(points)


def test_points_shape():
    W = rectangle_arc_workspace((0, 3), (0, 3), 1.0, (0.0, 1.0))
    with pytest.raises(ValueError, match="Expected points as an array of shape \\(m, 2\\) or \\(2,\\), got"):
        W.contains([[1.0, 2.0], [3.0]])
    with pytest.raises(ValueError, match="Expected points of shape \\(m, 2\\) or \\(2,\\), got shape \\(1, 3\\)"):
        W.distance([[1.0, 2.0, 3.0]])
    # valid forms are unchanged: one point (2,), exact sympy constants, an empty (0, 2) array
    assert W.contains([1.0, 1.0]).tolist() == [True]
    assert W.contains([sp.pi / 2, 1]).tolist() == [True]
    assert W.contains(np.zeros((0, 2))).shape == (0,)


@pytest.mark.parametrize("tol, match", [(-1e-9, "Expected tol to be a finite real number >= 0, got -1e-09"),
                                        (np.nan, "Expected tol to be a finite real number >= 0, got nan"),
                                        ("1e-9", "Expected tol to be a finite real number"),
                                        (sp.Symbol("t"), "Expected tol to be a finite real number >= 0, got t")])
def test_tolerances_validated(tol, match):
    W = rectangle_arc_workspace((0, 3), (0, 3), 1.0, (0.0, 1.0))
    with pytest.raises(ValueError, match=match):
        W.contains([[1.0, 1.0]], tol=tol)
    with pytest.raises(ValueError, match=match):
        W.preimage([[0.0, 0.0]], tol=tol)


def test_sample_reachable_bad_ranges_and_positions():
    for ranges, match in [([("a", 1)], "Expected range 1 low to be a finite real number, got 'a'"),
                          ([(0, 1), None], "Expected range 2 to be a \\(low, high\\) pair, got None"),
                          ([(0,)], "Expected range 1 to be a \\(low, high\\) pair"),
                          ([(0, np.inf)], "Expected range 1 high to be a finite real number, got inf"),
                          ([(np.nan, 1)], "Expected range 1 low to be a finite real number, got nan"),
                          (5, "Expected a sequence of \\(low, high\\) joint ranges, got 5"),
                          ([], "Expected at least one joint range")]:
        with pytest.raises(ValueError, match=match):
            sample_reachable(lambda q: (q[0], q[0]), ranges, 3)
    with pytest.raises(ValueError, match="Expected position\\(q\\) to return at least 2 finite coordinates"):
        sample_reachable(lambda q: (q[0],), [(0, 1)], 3)
    with pytest.raises(ValueError, match="Expected position\\(q\\) to return real coordinates"):
        sample_reachable(lambda q: "xy", [(0, 1)], 3)
    # exact sympy limits are numbers too
    q, _ = sample_reachable(lambda q: (q[0], q[0]), [(0, sp.pi)], 50, seed=3)
    assert 0 <= q.min() and q.max() <= np.pi


def test_no_module_converts_on_its_own():
    import robotics1.dh as dh
    import robotics1.workspace as ws
    assert not hasattr(dh, "_exact") and not hasattr(ws, "_exact")
    W = rectangle_arc_workspace((0, 4), (0, 3), 1, (-sp.pi / 4, sp.pi / 2))
    assert W.x_range == (0, 4) and all(isinstance(v, sp.Integer) for v in W.x_range)