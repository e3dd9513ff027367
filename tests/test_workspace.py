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
    with pytest.raises(ValueError, match="Expected x_range as \\(low, high\\) with low <= high"):
        rectangle_arc_workspace((3, 0), (0, 3), 1.0, (0.0, 1.0), check_size=False)
    with pytest.raises(ValueError, match="Expected the y range to be longer"):
        rectangle_arc_workspace((Q2m, Q2m + 3 * L), (Q1m, Q1m + L), L, (-sp.pi / 4, sp.pi / 2))
    with pytest.raises(ValueError, match="Expected a positive radius"):
        rectangle_arc_workspace((0, 3), (0, 3), -1.0, (0.0, 1.0))
    with pytest.raises(ValueError, match="Expected the x range to be longer"):
        rectangle_arc_workspace((0, 0.5), (0, 3), 1.0, (0.0, np.pi))
    with pytest.raises(ValueError, match="Expected points of shape"):
        rectangle_arc_workspace((0, 3), (0, 3), 1.0, (0.0, 1.0)).contains([1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="Expected range 1 as"):
        sample_reachable(lambda q: q, [(1, 0)], 3)
    with pytest.raises(ValueError, match="Expected n to be a positive integer"):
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
