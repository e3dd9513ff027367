r"""Planar workspaces: exact boundaries from straight segments and circular arcs.

The primary workspace of a planar robot whose two prismatic joints translate
the base of its last link over an axis-aligned rectangle, while its last link
(length :math:`L`) turns through a range of directions, is the Minkowski sum

.. math::

    W = \{(u, v) + L(\cos\varphi, \sin\varphi) :
          u \in [x_m, x_M],\ v \in [y_m, y_M],\ \varphi \in [\varphi_m, \varphi_M]\}

of a rectangle and a circular arc. :func:`rectangle_arc_workspace` returns its
exact boundary as a closed, counter-clockwise list of :class:`Segment` and
:class:`Arc` pieces, with their corner points and the exact enclosed area
(Green's theorem over the pieces), numerically or symbolically in the limits
and :math:`L` (from one definition, :mod:`robotics1._backend`).

How the boundary is found: when the rectangle is larger than the arc's
bounding box, every translate :math:`R + c` (:math:`c` on the arc) contains a
common point, the union is star-shaped, and each rectangle corner contributes
independently. Near a corner, e.g. the bottom-left one, a point is reached iff
it lies up-and-right of some arc point, so the boundary there is the
*staircase* through the Pareto-minimal points of the arc: sub-arcs where the
arc is not dominated, joined by horizontal and vertical steps. The other
corners are the same problem reflected. The combinatorics (which sub-arcs,
which steps) depend only on the angular range, so they are decided on the unit
circle in floating point; the coordinates are then built exactly.

:func:`sample_reachable` draws seeded joint samples through any forward
kinematics, to check a boundary independently (containment, tightness, area).

Examples
--------
>>> import sympy as sp
>>> W = rectangle_arc_workspace((0, 4), (0, 3), 1, (-sp.pi / 4, sp.pi / 2))
>>> [p.kind for p in W.pieces]
['arc', 'segment', 'segment', 'arc', 'segment', 'arc', 'segment', 'segment']
>>> W.vertices[:3]
((0, 1), (sqrt(2)/2, sqrt(2)/2), (sqrt(2)/2, -sqrt(2)/2))
>>> sp.nsimplify(W.area)
pi/4 + 2*sqrt(2) + 37/2
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np
import sympy as sp

from ._backend import backend, inputs
from .validation import finite, integer, number, positive, short, tolerance, value_range

__all__ = ["Segment", "Arc", "WorkspaceBoundary", "rectangle_arc_workspace", "sample_reachable"]

# ----------------------------------------------------------- named constants
#: Slack [rad] of the float decisions on angles: a multiple of pi/2 inside a
#: range, a critical angle inside [phi_m, phi_M], an angle on an arc's sweep, a
#: span of exactly 2 pi. Exact data (pi/2, -3 pi/4) become floats with errors
#: of ~1e-16 rad; 1e-12 absorbs them, and two distinct angles of a boundary
#: are never that close (the ranges are data given to far fewer digits).
ANGLE_SLACK = 1e-12

#: Decimals at which two float angles, or two coordinates on the unit circle,
#: are the same key (the same critical angle reached by two routes, or the
#: same abscissa when ordering the staircase): rounding leaves them ~1e-16
#: apart, 9 decimals merge that and nothing that should stay apart.
KEY_DECIMALS = 9

#: Ties on the unit circle (equal abscissae or ordinates of two arc points,
#: e.g. cos(-pi/4) and cos(pi/4) computed in floats): the rounding of cos/sin.
UNIT_TOL = 1e-9

#: Points of the dense float sample of the arc (plus its critical angles)
#: that decides which sub-arcs of a staircase are undominated and how large
#: the arc's bounding box is. Dominance changes only at critical angles,
#: which are always in the sample, so the sample only has to put a point
#: strictly inside every sub-arc between them: 4001 points over at most
#: 2 pi is a step of 1.6e-3 rad, far below the gap between distinct
#: critical angles of any range given to a few digits.
ARC_SAMPLES = 4001

#: Decimals of the float bounding-box extent turned into a rational for the
#: symbolic size check (``nsimplify``): 12 keeps its float accuracy.
EXTENT_DECIMALS = 12


# ------------------------------------------------------------------ pieces
@dataclass(frozen=True)
class Segment:
    """A straight boundary piece from ``start`` to ``end`` (2-tuples)."""

    start: tuple
    end: tuple
    kind = "segment"

    def reversed(self) -> "Segment":
        return Segment(self.end, self.start)

    def green(self, origin=(0, 0)):
        r"""Its contribution :math:`\tfrac12\int (x\,dy - y\,dx)` to the enclosed area,
        with ``x, y`` measured from ``origin`` (the sum over a closed boundary
        does not depend on it)."""
        (x0, y0), (x1, y1) = _from(self.start, origin), _from(self.end, origin)
        return (x0 * y1 - x1 * y0) / 2

    def points(self, n: int) -> np.ndarray:
        t = np.linspace(0.0, 1.0, n)[:, None]
        a, b = np.asarray(self.start, float), np.asarray(self.end, float)
        return a + t * (b - a)

    def evalf(self) -> "Segment":
        return Segment(tuple(float(v) for v in self.start), tuple(float(v) for v in self.end))

    def subs(self, mapping) -> "Segment":
        return Segment(_subs(self.start, mapping), _subs(self.end, mapping))


@dataclass(frozen=True)
class Arc:
    """A circular boundary piece: centre, radius, and the directed angle range
    ``start_angle -> end_angle`` (counter-clockwise when ``end > start``)."""

    center: tuple
    radius: object
    start_angle: object
    end_angle: object
    kind = "arc"

    @property
    def start(self):
        return _on_circle(self.center, self.radius, self.start_angle)

    @property
    def end(self):
        return _on_circle(self.center, self.radius, self.end_angle)

    def reversed(self) -> "Arc":
        return Arc(self.center, self.radius, self.end_angle, self.start_angle)

    def green(self, origin=(0, 0)):
        r"""Its contribution :math:`\tfrac12\int (x\,dy - y\,dx)`, with ``x, y``
        (so the centre ``c``) measured from ``origin``:

        .. math:: \tfrac12\left[r c_x(\sin\theta_1 - \sin\theta_0)
                  - r c_y(\cos\theta_1 - \cos\theta_0) + r^2(\theta_1 - \theta_0)\right]
        """
        (cx, cy), r, t0, t1 = _from(self.center, origin), self.radius, self.start_angle, self.end_angle
        bk = backend(cx, cy, r, t0, t1)
        return (r * cx * (bk.sin(t1) - bk.sin(t0)) - r * cy * (bk.cos(t1) - bk.cos(t0))
                + r * r * (t1 - t0)) / 2

    def points(self, n: int) -> np.ndarray:
        t = np.linspace(float(self.start_angle), float(self.end_angle), n)
        c, r = np.asarray(self.center, float), float(self.radius)
        return c + r * np.column_stack([np.cos(t), np.sin(t)])

    def evalf(self) -> "Arc":
        return Arc(tuple(float(v) for v in self.center), float(self.radius),
                   float(self.start_angle), float(self.end_angle))

    def subs(self, mapping) -> "Arc":
        return Arc(_subs(self.center, mapping), _subs((self.radius,), mapping)[0],
                   self.start_angle, self.end_angle)


def _from(point, origin):
    """``point`` measured from ``origin`` (exact when both are exact)."""
    return (point[0] - origin[0], point[1] - origin[1])


def _subs(values, mapping):
    return tuple(v.subs(mapping) if isinstance(v, sp.Basic) else v for v in values)


def _on_circle(center, r, angle):
    bk = backend(*center, r, angle)
    return (center[0] + r * bk.cos(angle), center[1] + r * bk.sin(angle))


# ---------------------------------------------------------------- boundary
@dataclass(frozen=True)
class WorkspaceBoundary:
    """A closed, counter-clockwise boundary made of segments and arcs.

    Attributes
    ----------
    pieces : tuple of Segment / Arc
        In order; each piece ends where the next one starts.
    radius, angle_range, x_range, y_range
        The data it was built from (for :meth:`preimage`).
    critical_angles : tuple
        The arc angles that generate the boundary's corners and steps.
    """

    pieces: tuple
    x_range: tuple
    y_range: tuple
    radius: object
    angle_range: tuple
    critical_angles: tuple

    @property
    def vertices(self) -> tuple:
        """The corner points: the start of every piece, in order."""
        return tuple(p.start for p in self.pieces)

    @property
    def area(self):
        """Exact enclosed area, by Green's theorem summed over the pieces.

        Coordinates are measured from the rectangle's lower-left corner: the
        terms are then of the size of the area itself, so floats neither
        cancel (a rectangle far from the origin) nor overflow to inf - inf."""
        origin = (self.x_range[0], self.y_range[0])
        with np.errstate(over="ignore", invalid="ignore"):   # an area beyond floats is inf, refused by the caller
            total = sum((p.green(origin) for p in self.pieces), 0)
        return sp.simplify(total) if isinstance(total, sp.Basic) else float(total)

    @property
    def symbolic(self) -> bool:
        return isinstance(self.area, sp.Basic) and bool(sp.sympify(self.area).free_symbols)

    def subs(self, mapping) -> "WorkspaceBoundary":
        """Substitute symbols (limits, radius) and return a float boundary."""
        pieces = tuple(p.subs(mapping).evalf() for p in self.pieces)
        return WorkspaceBoundary(pieces, tuple(float(sp.sympify(v).subs(mapping)) for v in self.x_range),
                                 tuple(float(sp.sympify(v).subs(mapping)) for v in self.y_range),
                                 float(sp.sympify(self.radius).subs(mapping)),
                                 tuple(float(v) for v in self.angle_range),
                                 tuple(float(v) for v in self.critical_angles))

    def evalf(self) -> "WorkspaceBoundary":
        """A float copy (for drawing and point tests)."""
        return self.subs({})

    def polyline(self, n_arc: int = 60) -> np.ndarray:
        """Points along the boundary (closed: last == first), ``n_arc`` per arc."""
        out = []
        for p in self.evalf().pieces:
            pts = p.points(n_arc if p.kind == "arc" else 2)
            out.append(pts[:-1])
        out.append(out[0][:1])
        return np.vstack(out)

    def sample(self, n_per_piece: int = 20) -> np.ndarray:
        """Points spread along every piece (end points included)."""
        return np.vstack([p.points(n_per_piece) for p in self.evalf().pieces])

    @property
    def perimeter(self) -> float:
        """Length of the boundary (float)."""
        return float(sum(_length(p) for p in self.evalf().pieces))

    def resample(self, n: int) -> np.ndarray:
        """``n`` points equally spaced by arc length along the boundary,
        starting at the first vertex, counter-clockwise (the closing point is
        not repeated)."""
        n = integer(n, "n", minimum=1)
        pieces = self.evalf().pieces
        lengths = np.array([_length(p) for p in pieces])
        cum = np.concatenate([[0.0], np.cumsum(lengths)])
        out = []
        for s in np.arange(n) * cum[-1] / n:
            k = min(int(np.searchsorted(cum, s, side="right")) - 1, len(pieces) - 1)
            t = (s - cum[k]) / lengths[k] if lengths[k] > 0 else 0.0
            out.append(_point_at(pieces[k], t))
        return np.array(out)

    def distance(self, points) -> np.ndarray:
        """Euclidean distance of each point (shape (m, 2), or (2,) for one) to
        the boundary; ``ValueError`` unless they are finite reals."""
        P = _points(points)
        best = np.full(len(P), np.inf)
        for p in self.evalf().pieces:
            if p.kind == "segment":
                a, b = np.asarray(p.start), np.asarray(p.end)
                ab = b - a
                t = np.clip(((P - a) @ ab) / max(ab @ ab, np.finfo(float).tiny), 0.0, 1.0)
                d = np.linalg.norm(P - (a + t[:, None] * ab), axis=1)
            else:
                c = np.asarray(p.center)
                ang = np.arctan2(P[:, 1] - c[1], P[:, 0] - c[0])
                inside = _in_sweep(ang, p.start_angle, p.end_angle)
                d_circle = np.abs(np.linalg.norm(P - c, axis=1) - p.radius)
                d_ends = np.minimum(np.linalg.norm(P - np.asarray(p.start), axis=1),
                                    np.linalg.norm(P - np.asarray(p.end), axis=1))
                d = np.where(inside, d_circle, d_ends)
            best = np.minimum(best, d)
        return best

    def contains(self, points, tol: float = 1e-9) -> np.ndarray:
        """Whether each point lies inside or on the boundary (within ``tol``,
        a length: it absorbs rounding for points on the boundary).

        Exact ray casting against the segments and arcs (no polygonal
        approximation of the arcs): a horizontal ray to the right, a piece
        crossed where its end heights straddle the ray's, an end at the ray's
        height counting as below it (so a vertex on the ray counts once, or
        twice where the boundary only touches the ray), arcs cut at the top
        and bottom of their circle into parts along which y is monotone.

        Raises
        ------
        ValueError
            For points that are not finite reals of shape (m, 2) or (2,), or
            a negative or non-finite ``tol``.
        """
        tol = tolerance(tol)
        P = _points(points)
        crossings = np.zeros(len(P), dtype=int)
        pieces = self.evalf().pieces
        for k, p in enumerate(pieces):
            # a piece ends at the height where the next one starts: one float for both
            y0, y1 = p.start[1], pieces[(k + 1) % len(pieces)].start[1]
            if p.kind == "segment":
                x0, x1 = p.start[0], p.end[0]
                if y0 == y1:
                    continue
                straddle = (y0 > P[:, 1]) != (y1 > P[:, 1])
                xi = x0 + (P[:, 1] - y0) * (x1 - x0) / (y1 - y0)  # y1 != y0 here
                crossings += straddle & (xi > P[:, 0])
            else:
                # the same rule on each part of the arc along which y is monotone
                (cx, cy), r = p.center, p.radius
                dy = P[:, 1] - cy
                h = np.sqrt(np.maximum(r * r - dy * dy, 0.0))
                for ya, yb, side in _monotone_parts(p, y0, y1):
                    straddle = (ya > P[:, 1]) != (yb > P[:, 1])
                    crossings += straddle & (cx + side * h > P[:, 0])
        inside = crossings % 2 == 1
        return inside | (self.distance(P) <= tol)

    def preimage(self, points, tol: float = 1e-9):
        """Joint-space pre-images ``(u, v, phi)`` of boundary points: the
        rectangle point ``(u, v)`` and arc angle ``phi`` with
        ``(u, v) + L (cos phi, sin phi)`` equal to the point.

        Every boundary point is generated by one of the critical arc angles
        (segments) or by its own angle about a rectangle corner (arcs); this
        tries them and returns the first whose ``(u, v)`` lies in the
        rectangle and ``phi`` in the angular range (within ``tol``).

        Returns
        -------
        array, shape (m, 3)

        Raises
        ------
        ValueError
            For a point that no configuration in range reaches, for points
            that are not finite reals of shape (m, 2) or (2,), or a negative
            or non-finite ``tol``.
        """
        tol = tolerance(tol)
        num = self.evalf()
        (xm, xM), (ym, yM), L = num.x_range, num.y_range, num.radius
        a0, a1 = num.angle_range
        P = _points(points)
        out = np.empty((len(P), 3))
        corners = [(xm, ym), (xM, ym), (xM, yM), (xm, yM)]
        for k, (X, Y) in enumerate(P):
            cands = list(num.critical_angles)
            for cx, cy in corners:
                cands.append(math.atan2(Y - cy, X - cx))
            for phi in cands:
                phi_in = _wrap_into(phi, a0, a1, tol)
                if phi_in is None:
                    continue
                u, v = X - L * math.cos(phi_in), Y - L * math.sin(phi_in)
                if xm - tol <= u <= xM + tol and ym - tol <= v <= yM + tol:
                    out[k] = (min(max(u, xm), xM), min(max(v, ym), yM), phi_in)
                    break
            else:
                raise ValueError(f"Expected a reachable boundary point, got ({X!r}, {Y!r}).")
        return out


def _length(p) -> float:
    if p.kind == "segment":
        return float(np.hypot(p.end[0] - p.start[0], p.end[1] - p.start[1]))
    return abs(float(p.radius) * (p.end_angle - p.start_angle))


def _point_at(p, t):
    """The point at fraction ``t`` of piece ``p``, a float piece (from ``evalf``)."""
    if p.kind == "segment":
        a, b = np.asarray(p.start), np.asarray(p.end)
        return a + t * (b - a)
    ang = p.start_angle + t * (p.end_angle - p.start_angle)
    return np.asarray(p.center) + p.radius * np.array([math.cos(ang), math.sin(ang)])


def _points(points) -> np.ndarray:
    """The points as a float array of shape (m, 2) (one point of shape (2,)
    becomes (1, 2)); finite real coordinates only."""
    try:
        A = np.asarray(points)
    except (TypeError, ValueError) as err:  # ragged nesting
        raise ValueError(f"Expected points as an array of shape (m, 2) or (2,), got {short(points)}.") from err
    if A.dtype.kind not in "iufO" or A.dtype.kind == "O" and any(
            v is None or isinstance(v, (bool, np.bool_, str, bytes)) for v in A.ravel()):
        raise ValueError(f"Expected points with real coordinates, got {short(points)} (dtype {A.dtype}).")
    try:
        P = A.astype(float)
    except (TypeError, ValueError) as err:  # e.g. a free symbol, a complex sympy number
        raise ValueError(f"Expected points with real coordinates, got {short(points)}.") from err
    if P.ndim == 1 and P.shape == (2,):
        P = P[None, :]
    if P.ndim != 2 or P.shape[1] != 2:
        raise ValueError(f"Expected points of shape (m, 2) or (2,), got shape {P.shape}.")
    if not np.isfinite(P).all():
        bad = P[~np.isfinite(P).all(axis=1)][0]
        raise ValueError(f"Expected points with finite coordinates, got ({float(bad[0])!r}, {float(bad[1])!r}).")
    return P


def _in_sweep(ang, t0, t1):
    """Whether angles ``ang`` lie on the sweep between t0 and t1 (ends included)."""
    lo, hi = (t0, t1) if t1 >= t0 else (t1, t0)
    rel = np.mod(np.asarray(ang) - lo, 2 * np.pi)
    return rel <= hi - lo + ANGLE_SLACK


def _monotone_parts(p, y_start, y_end):
    """The float arc ``p`` cut at the top and bottom of its circle (angles
    pi/2 + k pi strictly inside its sweep) into parts along which y is
    monotone: ``(y_a, y_b, side)`` per part, its end heights and ``side`` =
    +1 on the right half of the circle, -1 on the left. The arc's own end
    heights are given (those its neighbours share)."""
    (_, cy), r, t0, t1 = p.center, p.radius, p.start_angle, p.end_angle
    lo, hi = min(t0, t1), max(t0, t1)
    ks = range(math.floor((lo - math.pi / 2) / math.pi) + 1, math.ceil((hi - math.pi / 2) / math.pi))
    cuts = [(math.pi / 2 + k * math.pi, cy + (r if k % 2 == 0 else -r)) for k in ks]  # top for even k
    if t1 < t0:
        cuts.reverse()
    ends = [(t0, y_start), *cuts, (t1, y_end)]
    return [(ya, yb, 1.0 if math.cos((a + b) / 2) > 0 else -1.0)
            for (a, ya), (b, yb) in zip(ends, ends[1:])]


def _wrap_into(phi, a0, a1, tol):
    """``phi`` shifted by a multiple of 2 pi into [a0, a1], or None."""
    k = math.floor((phi - a0) / (2 * math.pi))
    for shift in (k, k + 1, k - 1):
        p = phi - shift * 2 * math.pi
        if a0 - tol <= p <= a1 + tol:
            return min(max(p, a0), a1)
    return None


# -------------------------------------------------------- the construction


def _critical_angles(a0, a1, bk):
    """Exact angles in [a0, a1]: the ends, the multiples of pi/2, and every
    angle sharing a cosine or a sine with one of those (where steps land)."""
    f0, f1 = float(a0), float(a1)
    base = [a0, a1]
    for k in range(math.ceil(f0 / (math.pi / 2) - ANGLE_SLACK), math.floor(f1 / (math.pi / 2) + ANGLE_SLACK) + 1):
        base.append(k * bk.pi / 2)
    found = {}
    for b in base:
        for c in (b, -b, bk.pi - b):  # the same cosine, the same sine
            fc = float(c)
            for k in range(math.floor((f0 - fc) / (2 * math.pi)) - 1, math.ceil((f1 - fc) / (2 * math.pi)) + 2):
                val = c + 2 * k * bk.pi  # numeric: the same float as fv
                fv = fc + 2 * k * math.pi
                if f0 - ANGLE_SLACK <= fv <= f1 + ANGLE_SLACK:
                    key = round(fv, KEY_DECIMALS)
                    if key not in found:
                        found[key] = val
    keys = sorted(found)
    return [found[k] for k in keys], keys


def _lower_left_staircase(a0, a1, bk):
    """The lower-left staircase of the unit arc [a0, a1] (normalized corner).

    Returns a list of elements, in order of increasing x: ("arc", psi_start,
    psi_end) and ("point", psi), each an undominated part of the arc.
    """
    angles, floats = _critical_angles(a0, a1, bk)
    dense = np.concatenate([np.asarray(floats), np.linspace(float(a0), float(a1), ARC_SAMPLES)])
    cx, cy = np.cos(dense), np.sin(dense)

    def undominated(psi):
        x, y = math.cos(psi), math.sin(psi)
        dom = (cx <= x + UNIT_TOL) & (cy <= y + UNIT_TOL) & (np.hypot(cx - x, cy - y) > UNIT_TOL)
        return not dom.any()

    elements = []
    keep_arc = [undominated(0.5 * (floats[i] + floats[i + 1])) for i in range(len(floats) - 1)]
    keep_pt = [undominated(f) for f in floats]
    i = 0
    n = len(floats)
    while i < n:
        if i < n - 1 and keep_arc[i]:
            j = i
            while j < n - 1 and keep_arc[j]:
                j += 1
            elements.append(("arc", i, j))
            i = j  # the end point belongs to the arc; it may also start the next element
            if not (i < n - 1 and keep_arc[i]):
                i += 1
        else:
            touches = (i > 0 and keep_arc[i - 1]) or (i < n - 1 and keep_arc[i])
            if keep_pt[i] and not touches:
                elements.append(("point", i))
            i += 1
    out = []
    for e in elements:
        if e[0] == "arc":
            ia, ib = e[1], e[2]
            # start = the end with the smaller x
            if math.cos(floats[ia]) <= math.cos(floats[ib]):
                out.append(("arc", angles[ia], angles[ib], floats[ia], floats[ib]))
            else:
                out.append(("arc", angles[ib], angles[ia], floats[ib], floats[ia]))
        else:
            out.append(("point", angles[e[1]], angles[e[1]], floats[e[1]], floats[e[1]]))
    # a full circle closes on itself: drop points repeating another element's end
    ends = [(math.cos(f), math.sin(f)) for e in out if e[0] == "arc" for f in (e[3], e[4])]
    out = [e for e in out if e[0] == "arc" or all(math.hypot(math.cos(e[3]) - x, math.sin(e[3]) - y) > UNIT_TOL
                                                  for x, y in ends)]
    out.sort(key=lambda e: (round(math.cos(e[3]), KEY_DECIMALS), -round(math.sin(e[3]), KEY_DECIMALS)))
    return out, angles


def _corner_pieces(corner, L, a0, a1, sx, sy, bk):
    """World pieces of the staircase at one rectangle corner, ordered from the
    vertical side's end to the horizontal side's end. ``sx, sy`` are the
    corner's outward signs (-1, -1 for bottom-left)."""
    # normalized angle psi <-> world angle phi: reflect x (phi = pi - psi), y (phi = -psi)
    def to_world(psi):
        phi = psi
        if sx > 0:
            phi = bk.pi - phi
        if sy > 0:
            phi = -phi
        return phi

    def to_norm_range():
        lo, hi = a0, a1
        if sy > 0:
            lo, hi = -hi, -lo
        if sx > 0:
            lo, hi = bk.pi - hi, bk.pi - lo
        return lo, hi

    n0, n1 = to_norm_range()
    elements, _ = _lower_left_staircase(n0, n1, bk)
    cx, cy = corner

    def world_point(psi):
        phi = to_world(psi)
        return (cx + L * bk.cos(phi), cy + L * bk.sin(phi))

    pieces = []
    prev_end = None  # (psi exact, psi float)
    for kind, pa, pb, fa, fb in elements:
        if prev_end is not None:
            # horizontal from the previous end to x of this start, then vertical down
            pe, fe = prev_end
            xe, ye = world_point(pe)
            xs, ys = world_point(pa)
            corner_pt = (xs, ye)
            if abs(math.cos(fa) - math.cos(fe)) > UNIT_TOL:
                pieces.append(Segment((xe, ye), corner_pt))
            if abs(math.sin(fe) - math.sin(fa)) > UNIT_TOL:
                pieces.append(Segment(corner_pt, (xs, ys)))
        if kind == "arc":
            pieces.append(Arc((cx, cy), L, to_world(pa), to_world(pb)))
        prev_end = (pb, fb)
    first = world_point(elements[0][1])
    last = world_point(elements[-1][2])
    return pieces, first, last


def rectangle_arc_workspace(x_range: Sequence, y_range: Sequence, radius, angle_range: Sequence,
                            check_size: bool = True) -> WorkspaceBoundary:
    r"""Exact boundary of ``[x_m, x_M] x [y_m, y_M]`` swept by the arc
    ``radius * (cos phi, sin phi)``, ``phi`` in ``angle_range``.

    Parameters
    ----------
    x_range, y_range : (low, high)
        The rectangle reached by the two prismatic joints (numbers or sympy).
    radius : positive number or sympy symbol
        Length of the last link.
    angle_range : (phi_m, phi_M)
        Directions of the last link [rad], measured from the x axis,
        ``0 <= phi_M - phi_m <= 2 pi``; numbers or exact sympy values (they fix
        the shape of the boundary).
    check_size : bool
        Require the rectangle to be wider and taller than the arc's bounding
        box (so the corners do not interact). With symbolic limits the check
        is done when sympy can decide it; otherwise it is the caller's
        assumption (as the exam's :math:`q_{i,M} - q_{i,m} > 2L`).

    Returns
    -------
    WorkspaceBoundary
        Counter-clockwise pieces starting at the bottom-left corner's staircase.

    Raises
    ------
    ValueError
        For reversed ranges, a span beyond 2 pi, a non-positive radius, or a
        rectangle too small for the corner-by-corner construction.
    """
    try:
        (xm, xM), (ym, yM), (a0, a1) = x_range, y_range, angle_range
    except (TypeError, ValueError) as err:
        raise ValueError(f"Expected (low, high) pairs for the ranges, got {x_range!r}, {y_range!r}, "
                         f"{angle_range!r}.") from err
    bk, (xm, xM, ym, yM, L, a0, a1) = inputs({"x_m": xm, "x_M": xM, "y_m": ym, "y_M": yM, "radius": radius,
                                              "phi_m": a0, "phi_M": a1})
    for name, angle in (("phi_m", a0), ("phi_M", a1)):
        if isinstance(angle, sp.Basic) and angle.free_symbols:
            raise ValueError(f"Expected numeric (exact or float) angle limits, got {name} = {angle}.")
    value_range((xm, xM), "x_range")
    value_range((ym, yM), "y_range")
    f0, f1 = float(a0), float(a1)
    if not 0 <= f1 - f0 <= 2 * math.pi + ANGLE_SLACK:
        raise ValueError(f"Expected 0 <= phi_M - phi_m <= 2*pi, got ({a0}, {a1}).")
    positive(L, "radius")

    # the arc's bounding box on the unit circle (float: it fixes the check only)
    dense = np.linspace(f0, f1, ARC_SAMPLES)
    crit = [float(c) for c in _critical_angles(a0, a1, bk)[0]]
    allp = np.concatenate([dense, crit])
    ext_x = float(np.cos(allp).max() - np.cos(allp).min())
    ext_y = float(np.sin(allp).max() - np.sin(allp).min())
    if check_size:
        for lo, hi, ext, name in ((xm, xM, ext_x, "x"), (ym, yM, ext_y, "y")):
            cond = sp.sympify(hi - lo - L * sp.nsimplify(round(ext, EXTENT_DECIMALS)))
            if cond.is_number and float(cond) <= 0 or cond.is_positive is False:
                raise ValueError(f"Expected the {name} range to be longer than the arc's extent "
                                 f"{ext:.4g}*radius, got {lo}..{hi} with radius {L}.")

    with np.errstate(over="ignore", invalid="ignore"):   # floats: corners beyond floats are refused below
        bl, fbl, gbl = _corner_pieces((xm, ym), L, a0, a1, -1, -1, bk)
        br, fbr, gbr = _corner_pieces((xM, ym), L, a0, a1, +1, -1, bk)
        tr, ftr, gtr = _corner_pieces((xM, yM), L, a0, a1, +1, +1, bk)
        tl, ftl, gtl = _corner_pieces((xm, yM), L, a0, a1, -1, +1, bk)
    pieces = (bl + [Segment(gbl, gbr)] + [p.reversed() for p in reversed(br)]
              + [Segment(fbr, ftr)] + tr + [Segment(gtr, gtl)]
              + [p.reversed() for p in reversed(tl)] + [Segment(ftl, fbl)])
    if bk.symbolic:
        pieces = [_simplified(p) for p in pieces]
    crit_all = tuple(_critical_angles(a0, a1, bk)[0])
    W = WorkspaceBoundary(tuple(pieces), (xm, xM), (ym, yM), L, (a0, a1), crit_all)
    if not bk.symbolic:   # floats: corners beyond the float range, or an area that overflows
        finite([p.start[0] for p in pieces], "x_range", (xm, xM), f"every corner's x (with radius = {L!r})")
        finite([p.start[1] for p in pieces], "y_range", (ym, yM), f"every corner's y (with radius = {L!r})")
        finite(W.area, "x_range", (xm, xM), f"the area (with y_range = {(ym, yM)!r}, radius = {L!r})")
    return W


def _simplified(p):
    if p.kind == "segment":
        return Segment(tuple(sp.simplify(v) for v in p.start), tuple(sp.simplify(v) for v in p.end))
    return Arc(tuple(sp.simplify(v) for v in p.center), p.radius,
               sp.simplify(p.start_angle), sp.simplify(p.end_angle))


# ---------------------------------------------------------------- sampling
def sample_reachable(position: Callable, ranges: Sequence, n: int, seed: int = 0):
    """Seeded uniform samples of the joint ranges, mapped through ``position``.

    Parameters
    ----------
    position : callable
        ``position(q) -> (x, y)`` for one joint vector ``q`` (e.g. the planar
        part of a DH chain's forward kinematics).
    ranges : sequence of (low, high)
        One range per joint.
    n : int
        Number of samples.
    seed : int
        For ``numpy.random.default_rng``.

    Returns
    -------
    q : array, shape (n, len(ranges))
    points : array, shape (n, 2)

    Examples
    --------
    >>> q, p = sample_reachable(lambda q: (q[0], q[1]), [(0, 1), (2, 3)], 5, seed=1)
    >>> p.shape, bool((p[:, 1] >= 2).all())
    ((5, 2), True)
    """
    n = integer(n, "n", minimum=1)
    lo, hi = [], []
    try:
        ranges = list(ranges)
    except TypeError as err:
        raise ValueError(f"Expected a sequence of (low, high) joint ranges, got {ranges!r}.") from err
    if not ranges:
        raise ValueError("Expected at least one joint range, got none.")
    for i, r in enumerate(ranges, start=1):
        a, b = (number(v, f"range {i}") for v in value_range(r, f"range {i}"))
        lo.append(a)
        hi.append(b)
    rng = np.random.default_rng(seed)
    q = rng.uniform(lo, hi, size=(n, len(lo)))
    pts = []
    for qi in q:
        out = position(qi)
        try:
            xy = np.asarray(out, dtype=float).ravel()[:2]
        except (TypeError, ValueError) as err:
            raise ValueError(f"Expected position(q) to return real coordinates (x, y, ...), got {out!r}.") from err
        if xy.shape != (2,) or not np.isfinite(xy).all():
            raise ValueError(f"Expected position(q) to return at least 2 finite coordinates, got {out!r}.")
        pts.append(xy)
    return q, np.array(pts)
