r"""Exercise 3, specified: the primary workspace of the planar PPR robot.

The tool point is ``p = (q2 - L sin q3, q1 + L cos q3)`` in the world frame
of Fig. 2; the answers are the boundary's corner points counter-clockwise,
the area and the kinds of the boundary's pieces. The exam gives the
prismatic limits as symbols (``q_i,M - q_i,m > 2L``) and the range of
``q3`` as numbers; the data file holds the book's numeric example.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp

from ..printing import number_text
from ..models import ppr_robot
from .datafile import load_data
from .parse import as_float, parse_value
from .grading import Alternative, Box, Group, value_box
from .text import PageText
from .spec import Answer, Control, DataError, Datum, Exercise, Grid, decimal_text, show_value, hooks

#: The exam's range of q3 [rad], exact (its own numbers; the data file's ``q3_min``, ``q3_max``).
#: what :func:`draw` draws besides the data's grids (the browser's ``draw.js`` reads it through
#: :mod:`robotics1.jsgen`): how much each prismatic range exceeds 2L, and the q3 range
#: ``[lo, lo + span] pi / 4`` with ``lo`` in ``[-6, 3)`` and ``span`` in ``[1, 6)``
DRAW = {"extra": Grid(0.2, 2.0, 0.1), "q3_lo": (-6, 3), "q3_span": (1, 6), "q3_step": 4}

#: the note of a variant that gets the edge case
EDGE_CASE = "the exam's range of q3"

EXAM_Q3 = tuple(parse_value(load_data()["ex3"][k], k) for k in ("q3_min", "q3_max"))


def relations(v: dict) -> None:
    """The exam's assumptions across the data: each prismatic range longer than 2L, a q3 range
    of at most a turn."""
    L = v["L"]
    for i in (1, 2):
        lo, hi = v[f"q{i}_min"], v[f"q{i}_max"]
        if not hi - lo > 2 * L:
            raise DataError(f"q{i}_max: expected q{i}_max - q{i}_min > 2L (the exam's assumption), "
                            f"got q{i}_max - q{i}_min = {show_value(hi - lo)} <= 2L = {show_value(2 * L)}.")
    if not v["q3_max"] >= v["q3_min"]:
        raise DataError(f"q3_max: expected q3_max >= q3_min, got {show_value(v['q3_max'])} < "
                        f"{show_value(v['q3_min'])}.")
    if not v["q3_max"] - v["q3_min"] <= 2 * sp.pi:
        raise DataError(f"q3_max: expected q3_max - q3_min <= 2*pi, got {show_value(v['q3_max'] - v['q3_min'])}.")


def draw(rng, edge: bool):
    """New limits, each prismatic range longer than 2L; the exam's q3 range if ``edge``, else a
    range of 1 to 5 eighths of a turn on a pi/4 grid."""
    L = SPEC.datum("L").grid.draw(rng)
    Lr = sp.Rational(L)
    q1m, q2m = SPEC.datum("q1_min").grid.draw(rng), SPEC.datum("q2_min").grid.draw(rng)
    extra = DRAW["extra"]                             # how much longer than 2L
    q1M = decimal_text(sp.Rational(q1m) + 2 * Lr + sp.Rational(extra.draw(rng)))
    q2M = decimal_text(sp.Rational(q2m) + 2 * Lr + sp.Rational(extra.draw(rng)))
    if edge:
        q3 = tuple(str(v) for v in EXAM_Q3)
    else:
        lo = int(rng.integers(*DRAW["q3_lo"]))        # q3_min = lo pi/4
        span = int(rng.integers(*DRAW["q3_span"]))    # q3_max - q3_min = span pi/4
        step = DRAW["q3_step"]
        q3 = (str(sp.pi * lo / step), str(sp.pi * (lo + span) / step))
    data = dict(L=L, q1_min=q1m, q1_max=q1M, q2_min=q2m, q2_max=q2M, q3_min=q3[0], q3_max=q3[1])
    return data, (EDGE_CASE if edge else None)


def compute(L, q1_min, q1_max, q2_min, q2_max, q3_min, q3_max):
    """The answers, and the package's ``ArcWorkspace`` (its boundary)."""
    f = lambda v: float(v) + 0.0   # noqa: E731
    W = ppr_robot.workspace(f(L), (f(q1_min), f(q1_max)), (f(q2_min), f(q2_max)), (f(q3_min), f(q3_max)))
    return {"vertices": [[f(x), f(y)] for x, y in W.vertices], "area": f(W.area),
            "pieces": [p.kind for p in W.pieces]}, W


def reachable(points, L, q1_range, q2_range, q3_range, n_q3: int = 361):
    """Which of the planar ``points`` (N x 2) some joint values in range reach: a search over
    ``n_q3`` values of q3, each giving the prismatic joints' values directly (independent of
    the package's boundary)."""
    points = np.asarray(points, dtype=float)
    (q1m, q1M), (q2m, q2M) = q1_range, q2_range
    ok = np.zeros(len(points), dtype=bool)
    for q3 in np.linspace(*q3_range, n_q3):
        u, v = points[:, 0] + L * np.sin(q3), points[:, 1] - L * np.cos(q3)
        ok |= (u >= q2m) & (u <= q2M) & (v >= q1m) & (v <= q1M)
    return ok


def check(d: dict, a: dict, W) -> list:
    """The workspace verified by sampling, by a search over q3 for each vertex, and its area by a grid."""
    L = as_float(d["L"])
    lim = [(as_float(d["q1_min"]), as_float(d["q1_max"])), (as_float(d["q2_min"]), as_float(d["q2_max"])),
           (as_float(d["q3_min"]), as_float(d["q3_max"]))]
    rng = np.random.default_rng(0)
    Q = np.column_stack([rng.uniform(*r, 5000) for r in lim])
    tips = np.column_stack([Q[:, 1] - L * np.sin(Q[:, 2]), Q[:, 0] + L * np.cos(Q[:, 2])])
    assert W.contains(tips).all(), "a sampled tip lies outside the boundary"
    V = np.array(a["vertices"])
    t = np.linspace(*lim[2], 40001)
    for x, y in V:
        u, v = x + L * np.sin(t), y - L * np.cos(t)
        tol = 1e-7       # the q3 grid step is < 1e-4 rad: cos/sin within 1e-8 of any angle
        assert ((u >= lim[1][0] - tol) & (u <= lim[1][1] + tol) & (v >= lim[0][0] - tol)
                & (v <= lim[0][1] + tol)).any(), f"vertex ({x}, {y}) is not reached"
    h = max(np.ptp(V[:, 0]), np.ptp(V[:, 1])) / 250     # 250 cells across: ~6e4 cells
    x0, x1 = V[:, 0].min() - 2 * h, V[:, 0].max() + 2 * h
    y0, y1 = V[:, 1].min() - 2 * h, V[:, 1].max() + 2 * h
    gx, gy = np.meshgrid(np.arange(x0 + h / 2, x1, h), np.arange(y0 + h / 2, y1, h))
    estimate = reachable(np.column_stack([gx.ravel(), gy.ravel()]), L, *lim).sum() * h * h
    rel = abs(estimate - a["area"]) / a["area"]
    assert rel < 0.01, f"grid area {estimate} vs {a['area']}"
    return ["5000 sampled joint values: every tip inside the boundary",
            f"every vertex P1..P{len(V)} is reached by joint values in range (search over q3)",
            f"area by a grid of {gx.size} cells {h:.3g} m wide: {estimate:.4f}, relative difference {rel:.1e} (< 1 %)"]


#: the statement (:attr:`robotics1.exam.spec.Exercise.statement`)
STATEMENT = (
    "The PPR planar robot of Fig. 2 of the exam (joint 1 slides along $y_w$, joint 2 along $x_w$, the last "
    "link of length $L = <<L>>$ m points along $y_w$ at $q_3 = 0$) has the direct kinematics "
    "$\\boldsymbol{p} = (q_2 - L\\sin q_3,\\ q_1 + L\\cos q_3)$ and the joint ranges "
    "$q_1 \\in [<<q1_min>>, <<q1_max>>]$ m, "
    "$q_2 \\in [<<q2_min>>, <<q2_max>>]$ m, "
    "$q_3 \\in [<<q3_min>>, <<q3_max>>]$ rad. Sketch its primary workspace, locate the "
    "corner points of its boundary and compute its area.")


def texts(d: dict, a: dict, result, figs: dict):
    """This exercise's page text: :attr:`robotics1.exam.spec.Exercise.texts`."""
    e = PageText(3, "A PPR planar robot")
    a3 = a
    rows = "\n".join(f"| $P_{{{k}}}$ | {number_text(x)} | {number_text(y)} | {p} |"
                     for k, ((x, y), p) in enumerate(zip(a3["vertices"], a3["pieces"]), start=1))
    e.solution = (
        "The workspace is the rectangle of $(q_2, q_1)$ swept by the arc that the tip describes for $q_3$ in "
        "its range (a Minkowski sum). Its boundary, counter-clockwise, from each corner point to the next:\n\n"
        "| point | $x_w$ [m] | $y_w$ [m] | piece to the next |\n|---|---|---|---|\n" + rows +
        f"\n\nIts area is ${number_text(a3['area'])}$ m$^2$.")
    e.figures = [("solution", figs["ex3"], "The primary workspace, its corner points, and the rectangle of "
                                          "$(q_2, q_1)$ (dashed).")]
    return e


#: The hints of this exercise's near misses, by name (read by the Practice pages' script too:
#: :func:`robotics1.jsgen.grading_tables`).
HINTS = {
    "rectangle": "That is the rectangle of $(q_2, q_1)$ alone: the workspace is that rectangle swept by the arc "
                 "of the last link (a Minkowski sum).",
    "x_link": r"The last link reaches beyond the prismatic joints: $x_w = q_2 - L \sin q_3$.",
    "y_link": r"The last link reaches beyond the prismatic joints: $y_w = q_1 + L \cos q_3$.",
}


def grading(d: dict, a: dict, result) -> tuple:
    """This exercise's answer key (:func:`robotics1.exam.grading.answer_key`): the area and the
    extreme coordinates, with the near misses of leaving out the last link."""
    L, q1m, q1M, q2m, q2M = (as_float(d[k]) for k in ("L", "q1_min", "q1_max", "q2_min", "q2_max"))
    V = np.array(a["vertices"])
    rows = [("area", "area [m²]", a["area"], 3, [((q1M - q1m) * (q2M - q2m), HINTS["rectangle"])]),
            ("xmax", "largest $x_w$ reached [m]", float(V[:, 0].max()), 3, [(q2M, HINTS["x_link"])]),
            ("ymin", "smallest $y_w$ reached [m]", float(V[:, 1].min()), 3, [(q1m, HINTS["y_link"])])]
    return tuple(Group(k, label, (Box(k, label, dec),), (Alternative((value_box(k, v),)),),
                       tuple(Alternative((value_box(k, m),), hint) for m, hint in misses))
                 for k, label, v, dec, misses in rows)


_Q3_DEG = [math.degrees(float(v)) for v in EXAM_Q3]
_LIMIT = dict(step=0.1)

SPEC = Exercise(
    key="ex3",
    statement=STATEMENT,
    title="DH frames, kinematics and workspace of a planar PPR robot",
    data=(
        Datum("L", "the last link's length", "m", "L", assume="> 0", grid=Grid(0.3, 1.0, 0.1)),
        Datum("q1_min", "the lower limit of q1", "m", r"q_{1,m}", grid=Grid(0, 1.5, 0.5)),
        Datum("q1_max", "the upper limit of q1", "m", r"q_{1,M}"),
        Datum("q2_min", "the lower limit of q2", "m", r"q_{2,m}", grid=Grid(0, 1.5, 0.5)),
        Datum("q2_max", "the upper limit of q2", "m", r"q_{2,M}"),
        Datum("q3_min", "the lower limit of q3", "rad", r"q_{3,m}"),
        Datum("q3_max", "the upper limit of q3", "rad", r"q_{3,M}"),
    ),
    answers=(
        Answer("vertices", "the boundary's corner points (x_w, y_w), counter-clockwise", "m"),
        Answer("area", "the primary workspace's area", "m^2", "A"),
        Answer("pieces", "the kinds of the boundary's pieces (segment or arc)"),
    ),
    controls=(
        Control("q1_", "q1 [m]", lo=0.0, hi=3.0, step=0.05, start=1.0),
        Control("q2_", "q2 [m]", lo=0.0, hi=3.0, step=0.05, start=1.2),
        Control("q3_deg", "q3 [deg]", lo=_Q3_DEG[0], hi=_Q3_DEG[1], step=5, start=-30),
        Control("q1_min", "q1,m", lo=0.0, hi=1.5, datum="q1_min", **_LIMIT),
        Control("q1_max", "q1,M", lo=1.0, hi=3.0, datum="q1_max", **_LIMIT),
        Control("q2_min", "q2,m", lo=0.0, hi=1.5, datum="q2_min", **_LIMIT),
        Control("q2_max", "q2,M", lo=1.0, hi=3.0, datum="q2_max", **_LIMIT),
        Control("L_", "L [m]", lo=0.1, hi=0.8, step=0.05, datum="L"),
    ),
    **hooks(globals()),
    assumes="q1_max - q1_min > 2L, q2_max - q2_min > 2L, q3_min <= q3_max <= q3_min + 2*pi",
    package_names={"radius": "L", "x_range low": "q2_min", "x_range high": "q2_max", "x_range": "q2_min, q2_max",
                   "y_range low": "q1_min", "y_range high": "q1_max", "y_range": "q1_min, q1_max",
                   "x_m": "q2_min", "x_M": "q2_max", "y_m": "q1_min", "y_M": "q1_max",
                   "phi_m": "q3_min + pi/2", "phi_M": "q3_max + pi/2", "x range": "q2 range (q2_min, q2_max)",
                   "y range": "q1 range (q1_min, q1_max)", "q1_range": "q1_min, q1_max",
                   "q2_range": "q2_min, q2_max", "q3_range": "q3_min, q3_max"},
)
