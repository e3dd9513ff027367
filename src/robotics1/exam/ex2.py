r"""Exercise 2, specified: the final pose of a cylinder that rolls, then turns twice.

The cylinder (height ``h``, radius ``r``) rolls without slipping by ``d``
along ``y_w``, turns by ``vartheta`` about ``z_w``, then by ``varphi`` about
its current ``z_c``: the answer is its final pose ``wTc``.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp

from ..printing import matrix_latex
from ..models.rolling_cylinder import cylinder_pose, initial_pose
from .ex1 import angle_on_grid
from .parse import as_float
from .grading import Alternative, Box, Group, equal, matrix_group
from .text import PageText
from .spec import Answer, Control, Datum, Exercise, Grid, hooks

#: what :func:`draw` draws the two turns from (``k pi / 6``, ``k`` in ``[-5, 7)``, not 0), besides
#: the data's grids; the browser's ``draw.js`` reads it through :mod:`robotics1.jsgen`
DRAW = {"turn": {"lo": -5, "hi": 7, "step": 6}}

EDGE_CASE = "edge case: d = pi r / 2, a quarter turn (x_c ends along -z_w before the turns)"


def draw(rng, edge: bool):
    """New data: a cylinder on a 5 cm grid, a distance, two turns on a pi/6 grid; the quarter turn if ``edge``."""
    h, r = SPEC.datum("h").grid.draw(rng), SPEC.datum("r").grid.draw(rng)
    d = str(sp.pi * sp.Rational(r) / 2) if edge else SPEC.datum("d").grid.draw(rng)
    turn = (DRAW["turn"]["lo"], DRAW["turn"]["hi"], DRAW["turn"]["step"])
    data = dict(h=h, r=r, d=d, vartheta=angle_on_grid(rng, *turn, nonzero=True),
                varphi=angle_on_grid(rng, *turn, nonzero=True))
    return data, (EDGE_CASE if edge else None)


def compute(h, r, d, vartheta, varphi):
    """The final pose, as a nested list and as the package's 4x4 array."""
    T = cylinder_pose(*(float(v) for v in (h, r, d, vartheta, varphi)))
    return {"wTc": (np.asarray(T, dtype=float) + 0.0).tolist()}, T


def check(d: dict, a: dict, pose) -> list:
    """The pose rebuilt with scipy's ``Rotation``: rolling without slipping turns the body by
    ``-d/r`` about ``z_c`` while its axis moves by ``d``; only the rest pose comes from the model."""
    from scipy.spatial.transform import Rotation

    from .parse import close

    h, r, dd, th, ph = (as_float(d[k]) for k in SPEC.keys)
    T = np.array(a["wTc"])
    Rz = Rotation.from_euler("z", th).as_matrix()
    rest = np.asarray(initial_pose(h, r), dtype=float)
    e1 = close(T[:3, 3], Rz @ (rest[:3, 3] + [0, dd, 0]), 1e-12, "origin")
    e2 = close(T[:3, :3], Rz @ rest[:3, :3] @ Rotation.from_euler("z", ph - dd / r).as_matrix(), 1e-12, "rotation")
    return [f"origin = Rz(vartheta) (h/2, d, r) and R = Rz(vartheta) R_in Rz(varphi - d/r) by scipy, "
            f"to {max(e1, e2):.0e}"]


#: the statement (:attr:`robotics1.exam.spec.Exercise.statement`)
STATEMENT = (
    "A cylinder of height $h = <<h>>$ m and radius $r = <<r>>$ m lies on the plane "
    "$(x_w, y_w)$ as in Fig. 1 of the exam: frame $RF_c$ at its centre $(h/2, 0, r)$, $z_c$ along $x_w$, "
    "$x_c$ along $y_w$. It rolls without slipping by $d = <<d>>$ m in the $y_w$ direction, then "
    "turns by $\\vartheta = <<vartheta>>$ about the original $z_w$ axis, then by "
    "$\\varphi = <<varphi>>$ about the current $z_c$ axis. Find ${}^w\\boldsymbol{T}_c$.")


def texts(d: dict, a: dict, result, figs: dict):
    """This exercise's page text: :attr:`robotics1.exam.spec.Exercise.texts`."""
    e = PageText(2, "A rolling cylinder")
    T = a["wTc"]
    e.solution = (
        "With $\\alpha = -d/r$ (the roll turns the body clockwise about $z_c$), "
        "${}^w\\boldsymbol{T}_c = \\boldsymbol{T}_\\vartheta\\,{}^w\\boldsymbol{T}_c^{in}\\,\\boldsymbol{T}_d\\,"
        f"\\boldsymbol{{T}}_\\varphi = {matrix_latex(T)}$ (the turn about the fixed $z_w$ on the left, the motions "
        "about current axes on the right).")
    e.figures = [("statement", figs["ex2-rest"], "The cylinder at rest, with these $h$ and $r$."),
                 ("solution", figs["ex2-end"], "The cylinder in its final pose ${}^w\\boldsymbol{T}_c$.")]
    return e


_ANGLE = dict(lo=-math.pi, hi=math.pi, step=math.pi / 24)

#: The hints of this exercise's near misses, by name (read by the Practice pages' script too:
#: :func:`robotics1.jsgen.grading_tables`).
HINTS = {
    "roll_sign": r"The roll turns the body clockwise about $z_c$: $\alpha = -d/r$, not $+d/r$.",
    "no_roll": r"Rolling without slipping also turns the body: $\boldsymbol{T}_d = \mathrm{Trans}_x(d)\,\boldsymbol{R}_z(-d/r)$, "
               "not the translation alone.",
    "varphi_fixed": r"$\varphi$ turns about the current $z_c$, so its rotation post-multiplies (on the right); here it was "
                    r"applied about the fixed $z_w$.",
    "vartheta_current": r"$\vartheta$ turns about the original (fixed) $z_w$, so its rotation pre-multiplies (on the left); here it "
                        "was applied about the current axis.",
    "transposed": r"This is the transpose: the columns of ${}^w\boldsymbol{R}_c$ are $x_c, y_c, z_c$ in the world frame.",
    "centre": r"The turn $\vartheta$ about $z_w$ moves the centre too: $O_c = \boldsymbol{R}_z(\vartheta)\,(h/2, d, r)$.",
}


def grading(d: dict, a: dict, result) -> tuple:
    """This exercise's answer key (:func:`robotics1.exam.grading.answer_key`): every entry of the
    orientation and of the position of ${}^w T_c$, with the near misses of the usual mistakes."""
    h, r, dist, th, ph = (as_float(d[k]) for k in SPEC.keys)
    T = np.array(a["wTc"])
    wrong = [(cylinder_pose(h, r, dist, th, ph + 2 * dist / r), HINTS["roll_sign"]),
             (cylinder_pose(h, r, dist, th, ph + dist / r), HINTS["no_roll"]),
             (cylinder_pose(h, r, dist, th + ph, 0.0), HINTS["varphi_fixed"]),
             (cylinder_pose(h, r, dist, 0.0, th + ph), HINTS["vartheta_current"])]
    transposed = [(T[:3, :3].T, HINTS["transposed"])]
    R = matrix_group("R", r"${}^w\boldsymbol{R}_c$", r"{}^w\boldsymbol{R}_c", T, 3, 3, wrong + transposed)
    keys = ("p_x", "p_y", "p_z")
    p_boxes = tuple(Box(k, f"${k}$ of $O_c$ [m]") for k in keys)
    p_wrong = [(M[:3, 3], hint) for M, hint in wrong]
    p_wrong.append(((h / 2, dist, r), HINTS["centre"]))
    p = Group("p", "$O_c$", p_boxes, (Alternative(equal(keys, T[:3, 3])),),
              tuple(Alternative(equal(keys, v), hint) for v, hint in p_wrong))
    return (R, p)


SPEC = Exercise(
    key="ex2",
    statement=STATEMENT,
    title="The pose of a rolling cylinder",
    data=(
        Datum("h", "the cylinder's height", "m", "h", assume="> 0", grid=Grid(0.2, 1.0, 0.05)),
        Datum("r", "the cylinder's radius", "m", "r", assume="> 0", grid=Grid(0.05, 0.3, 0.05)),
        Datum("d", "the rolled distance", "m", "d", assume=">= 0", note="(the exam's d > 0)",
              grid=Grid(0.2, 3.0, 0.1)),
        Datum("vartheta", "the turn about z_w", "rad", r"\vartheta"),
        Datum("varphi", "the turn about the current z_c", "rad", r"\varphi"),
    ),
    answers=(Answer("wTc", "the cylinder's final pose in the world frame", "m", r"{}^w\mathbf{T}_c"),),
    controls=(
        Control("h", "h [m]", lo=0.1, hi=1.0, step=0.05, datum="h"),
        Control("r", "r [m]", lo=0.05, hi=0.5, step=0.05, datum="r"),
        Control("d", "d [m]", lo=0.0, hi=3.0, step=0.05, datum="d"),
        Control("vartheta", "ϑ [rad]", datum="vartheta", **_ANGLE),
        Control("varphi", "φ [rad]", datum="varphi", **_ANGLE),
    ),
    **hooks(globals()),
    package_names={"rolled angle": "rolled angle", "angle": "d/r"},
)
