r"""Student notebooks: each chapter and each Practice set with answer cells that say right or wrong.

``./run student`` (``robotics1 student --out DIR``) writes, for every chapter
``book/exerciseN.ipynb`` and every Practice set (the seeds of
``robotics1.variants.PRACTICE_SEEDS``), a notebook in which each step's
solution is replaced by three cells: a Markdown cell saying what to find, an
answer cell to fill in (``answer = {"J_l": ..., ...}``: replace each ``...``)
and a check cell (``check.step(2, answer)``) whose output says, box by box,
right or wrong, with the hints of ``robotics1.exam.grading``: the same
rules as the Practice pages (a number is right within half a unit of the last
decimal asked, every correct alternative accepted). The statement, the data,
the figures and the set-up cells before the first step stay as they are; the
solutions, the animations, the Play sections and the Summary go.

What each step asks is a fact about its exercise, kept here once
(``STEPS``): the groups of the answer key it grades, the formulas it asks
for, or, for a step with nothing to hand in (a discussion, checks of the
chapter's own results), why nothing is checked. A formula (a result with no
number, such as a rotation matrix of symbolic angles) is checked by
:func:`check_formula`: the student's sympy expression and the package's own
function are evaluated at seeded sample points of the symbols and must agree
there (to ``FORMULA_TOL``), which accepts every equivalent way of writing
it without running a slow ``simplify``.

No answer is stored in a student notebook: its check cells call
:func:`checker`, which computes the answer key from the exercise's data with the
installed package when the cell runs (the data are in the notebook anyway).

Examples
--------
>>> check = checker("ex4")
>>> check.step(2, {"J_l": "0.284"}).right
True
>>> check.step(2, {"J_l": ...}).right
False
"""

from __future__ import annotations

import copy
import dataclasses
import json
import math
import pathlib
import re
from typing import Callable

import numpy as np

from .exam.grading import MARKS

__all__ = ["FORMULA_TOL", "FORMULA_SAMPLES", "Formula", "Step", "STEPS", "FormulaVerdict", "StepReport",
           "Checker", "checker", "check_formula", "student_chapter", "student_practice", "notebook_name",
           "write_all", "main"]

#: Agreement asked of a formula at each sample point, relative to the size of the package's
#: value: far above the rounding of a double (1e-16), far below any real difference.
FORMULA_TOL = 1e-9
#: Sample points per formula: a wrong expression that agrees with the right one at this many
#: seeded random points of every symbol is, in practice, never met.
FORMULA_SAMPLES = 6
#: The seed of the sample points (the same points every run).
SAMPLE_SEED = 20241122

STEP_HEADING = re.compile(r"^## Step (\d+) — ")
#: The cell metadata that marks what the student notebooks add (the tests find the cells by it).
ROLE = "robotics1_student"


# ------------------------------------------------------------------ what each step asks
def _uniform(rng, names, lo=-math.pi, hi=math.pi):
    return {n: float(rng.uniform(lo, hi)) for n in names}


@dataclasses.dataclass(frozen=True)
class Formula:
    """One symbolic result a step asks for.

    ``name`` is its key in the answer dictionary, ``what`` says it in Markdown,
    ``symbols`` are the names it may use (declared for the student in the
    answer cell, with ``assumptions``), ``shape`` its shape (``()`` a scalar),
    ``reference`` the package's own function of a sample point (symbol name ->
    float), ``sample`` draws a point from a ``numpy`` generator, and
    ``through`` (optional) maps the student's value at a point before the
    comparison (e.g. joint values through the forward kinematics, so that
    either inverse-kinematics branch and any equivalent ATAN2 form are right).
    ``misses`` are the near misses of the usual mistakes: ``(function of a sample point,
    hint)`` pairs; a wrong answer that agrees with one of them gets its hint.
    """

    name: str
    what: str
    symbols: tuple[str, ...]
    reference: Callable
    shape: tuple = ()
    sample: Callable | None = None
    through: Callable | None = None
    assumptions: str = "real=True"
    misses: tuple = ()

    def point(self, rng) -> dict:
        """One sample point (symbol name -> float)."""
        return self.sample(rng) if self.sample else _uniform(rng, self.symbols)


@dataclasses.dataclass(frozen=True)
class Step:
    """What one step of a chapter asks: ``find`` (Markdown), the answer key's ``groups`` it
    grades, the ``formulas`` it asks for, or ``remark``: why there is nothing to check."""

    number: int
    find: str
    groups: tuple[str, ...] = ()
    formulas: tuple[Formula, ...] = ()
    remark: str = ""

    @property
    def checked(self) -> bool:
        """Whether the step has an answer cell and a check cell."""
        return bool(self.groups or self.formulas)


# the package's functions as references (imported when a check runs)
def _r_in(p):
    from .rotations import rotation_from_euler
    return rotation_from_euler("ZXY", (p["alpha"], p["beta"], p["gamma"]), axes="moving")


def _r_in_fixed(p):
    from .rotations import rotation_from_euler
    return rotation_from_euler("ZXY", (p["alpha"], p["beta"], p["gamma"]), axes="fixed")


def _r_fin(p):
    from .rotations import rotation_from_axis_angle
    return rotation_from_axis_angle((p["r_x"], p["r_y"], p["r_z"]), p["theta"])


def _r_fin_back(p):
    return _r_fin(p).T


def _unit_axis(rng):
    v = rng.normal(size=3)
    v = v / np.linalg.norm(v)
    return {"r_x": float(v[0]), "r_y": float(v[1]), "r_z": float(v[2]), "theta": float(rng.uniform(-3, 3))}


def _r_rpy(p):
    from .rotations import rotation_from_euler
    return rotation_from_euler("YXY", (p["phi"], p["chi"], p["psi"]), axes="fixed")


def _r_rpy_moving(p):
    from .rotations import rotation_from_euler
    return rotation_from_euler("YXY", (p["phi"], p["chi"], p["psi"]), axes="moving")


def _cyl(rng):
    return {"h": float(rng.uniform(0.2, 2)), "r": float(rng.uniform(0.05, 1)), "d": float(rng.uniform(-3, 3)),
            "vartheta": float(rng.uniform(-3, 3)), "varphi": float(rng.uniform(-3, 3))}


def _wtc_in(p):
    from .models.rolling_cylinder import initial_pose
    return initial_pose(p["h"], p["r"])


def _t_d(p):
    from .models.rolling_cylinder import rolling
    return rolling(p["d"], p["r"])


def _t_2(p):
    from .models.rolling_cylinder import initial_pose, rolling
    from .transforms import rotation_transform
    return rotation_transform("z", p["vartheta"]) @ initial_pose(p["h"], p["r"]) @ rolling(p["d"], p["r"])


def _wtc(p):
    from .models.rolling_cylinder import cylinder_pose
    return cylinder_pose(p["h"], p["r"], p["d"], p["vartheta"], p["varphi"])


def _ppr_point(rng):
    return {"q1": float(rng.uniform(-2, 2)), "q2": float(rng.uniform(-2, 2)), "q3": float(rng.uniform(-3, 3)),
            "L": float(rng.uniform(0.1, 2))}


def _ppr_position(p):
    from .models.ppr_robot import dh_chain
    return np.asarray(dh_chain(p["L"]).fk([p["q1"], p["q2"], p["q3"]]), dtype=float)[:3, 3]


def _area_point(rng):
    L = float(rng.uniform(0.1, 1))
    q1m, q2m = (float(rng.uniform(-2, 2)) for _ in range(2))
    return {"L": L, "q_1m": q1m, "q_1M": q1m + 2 * L + float(rng.uniform(0.1, 2)),
            "q_2m": q2m, "q_2M": q2m + 2 * L + float(rng.uniform(0.1, 2))}


def _area(p):
    from .exam import exam_values
    from .models.ppr_robot import workspace
    v = exam_values("ex3")
    q3 = (float(v["q3_min"]), float(v["q3_max"]))
    return workspace(p["L"], (p["q_1m"], p["q_1M"]), (p["q_2m"], p["q_2M"]), q3).area


def _rppr_q(rng):
    return {"q1": float(rng.uniform(-3, 3)), "q2": float(rng.uniform(-2, 2)), "q3": float(rng.uniform(-2, 2)),
            "q4": float(rng.uniform(-3, 3)), "L": float(rng.uniform(0.2, 2))}


def _t04(p):
    from .models.rppr_robot import dh_chain
    return np.asarray(dh_chain(p["L"]).fk([p["q1"], p["q2"], p["q3"], p["q4"]]), dtype=float)


def _det_j(p):
    from .models.rppr_robot import jacobian_determinant
    return jacobian_determinant([p["q1"], p["q2"], p["q3"], p["q4"]], p["L"])


def _regular_target(rng):
    """A target strictly outside the singular cylinder (two solutions)."""
    L, alpha = float(rng.uniform(0.2, 2)), float(rng.uniform(-1.5, 1.5))
    rho = L * abs(math.cos(alpha)) + float(rng.uniform(0.2, 2))
    t = float(rng.uniform(-math.pi, math.pi))
    return {"p_x": rho * math.cos(t), "p_y": rho * math.sin(t), "p_z": float(rng.uniform(-2, 2)),
            "alpha": alpha, "L": L}


def _target(p):
    return np.array([p["p_x"], p["p_y"], p["p_z"], p["alpha"]])


def _task_of(q, p):
    from .models.rppr_robot import task_vector
    return np.asarray(task_vector([float(v) for v in np.ravel(q)], p["L"]), dtype=float)


def _ws1(p):
    from .models.rppr_robot import ws1_radius
    return ws1_radius(p["alpha"], p["L"])


def _ws1_point(rng):
    return {"alpha": float(rng.uniform(-3, 3)), "L": float(rng.uniform(0.1, 2))}


def _radii(rng):
    return {n: float(rng.uniform(0.1, 50)) for n in ("r_m", "r_e", "r_l")}


def _reduction(a, b):
    def ref(p):
        from .models.gear_train import GEAR_NAMES, gear_train
        return gear_train(p["r_m"], p["r_e"], p["r_l"]).reduction(GEAR_NAMES[a], GEAR_NAMES[b])
    return ref


def _inverse(ref):
    return lambda p: 1 / ref(p)


_n_me, _n_el, _n = _reduction(0, 1), _reduction(1, 2), _reduction(0, 2)

_CHECKS_REMARK = ("nothing to hand in: this step checks the results above by independent routes; "
                  "do the same with yours (the check cells above already compared them with the package).")

#: What each step of each chapter asks, by exercise and step number (one entry per
#: ``## Step k`` heading of ``book/exerciseN.ipynb``; ``tests/test_student.py`` checks both ways).
STEPS: dict[str, dict[int, Step]] = {
    "ex1": {s.number: s for s in (
        Step(1, "the rotation matrix of the ZXY Euler angles about moving axes, as a function of the angles",
             formulas=(Formula("R_in", r"$\boldsymbol{R}_{in}(\alpha, \beta, \gamma)$, a 3×3 sympy Matrix",
                               ("alpha", "beta", "gamma"), _r_in, (3, 3),
                               misses=((_r_in_fixed, "This is the ZXY sequence about the fixed axes, "
                                                     "R_y(γ) R_x(β) R_z(α): about moving axes each rotation "
                                                     "post-multiplies, R_z(α) R_x(β) R_y(γ)."),)),)),
        Step(2, "Rodrigues' formula: the rotation about the unit axis $\\boldsymbol{r}$ by $\\theta$",
             formulas=(Formula("R_fin", r"$\boldsymbol{R}(\boldsymbol{r}, \theta)$ for a unit axis "
                               r"$\boldsymbol{r} = (r_x, r_y, r_z)$, a 3×3 sympy Matrix",
                               ("r_x", "r_y", "r_z", "theta"), _r_fin, (3, 3), _unit_axis,
                               misses=((_r_fin_back, "This is the rotation by −θ (the transpose): the sign "
                                                     "of the S(r) sin θ term is +."),)),)),
        Step(3, "the relative rotation $\\boldsymbol{R}_{if} = \\boldsymbol{R}_i^T\\boldsymbol{R}_f$ with the "
                "exam's data", groups=("R_if",)),
        Step(4, "the rotation matrix of the RPY angles about the fixed axes YXY, as a function of the angles",
             formulas=(Formula("R_rpy", r"$\boldsymbol{R}(\phi, \chi, \psi)$ of YXY about fixed axes, "
                               "a 3×3 sympy Matrix", ("phi", "chi", "psi"), _r_rpy, (3, 3),
                               misses=((_r_rpy_moving, "This is YXY about the moving axes, R_y(φ) R_x(χ) "
                                                       "R_y(ψ): about fixed axes each rotation pre-multiplies, "
                                                       "R_y(ψ) R_x(χ) R_y(φ)."),)),)),
        Step(5, "$\\sigma$ and both solutions $(\\phi, \\chi, \\psi)$ of the inverse problem (in either order)",
             groups=("sigma", "angles")),
        Step(6, "", remark=_CHECKS_REMARK),
        Step(7, "", remark="nothing to hand in: a discussion of the singular case. Try it on a Practice set "
                           "whose Exercise 1 is singular, where the boxes take `free` and the fixed combination."),
    )},
    "ex2": {s.number: s for s in (
        Step(1, "the initial pose of the cylinder's frame",
             formulas=(Formula("wTc_in", r"${}^w\boldsymbol{T}_c^{in}(h, r)$, a 4×4 sympy Matrix", ("h", "r"),
                               _wtc_in, (4, 4), _cyl, assumptions="positive=True"),)),
        Step(2, "the displacement of the rolling, $\\boldsymbol{T}_d$, as a function of $d$ and $r$",
             formulas=(Formula("T_d", r"$\boldsymbol{T}_d(d, r)$, a 4×4 sympy Matrix", ("d", "r"), _t_d, (4, 4),
                               _cyl),)),
        Step(3, "the pose after the rotation $\\vartheta$ about the original $z_w$",
             formulas=(Formula("T_2", r"$\boldsymbol{T}_2(h, r, d, \vartheta)$, a 4×4 sympy Matrix",
                               ("h", "r", "d", "vartheta"), _t_2, (4, 4), _cyl),)),
        Step(4, "the final pose ${}^w\\boldsymbol{T}_c$ as a function of the data",
             formulas=(Formula("wTc", r"${}^w\boldsymbol{T}_c(h, r, d, \vartheta, \varphi)$, a 4×4 sympy Matrix",
                               ("h", "r", "d", "vartheta", "varphi"), _wtc, (4, 4), _cyl),)),
        Step(5, "", remark="nothing to hand in: the hint's checks with simpler data; try them on your "
                           "matrix of Step 4 ($d = 2\\pi r$, $d = \\pi r / 2$, $\\vartheta = \\pi/2$)."),
        Step(6, "the final pose ${}^w\\boldsymbol{T}_c$ with the exam's data (its first three rows)",
             groups=("R", "p")),
    )},
    "ex3": {s.number: s for s in (
        Step(1, "", remark="nothing is checked here: the DH frames are a choice (signs, origins), so no one "
                           "table is *the* answer; Step 4's direct kinematics checks what they give."),
        Step(2, "", remark="nothing is checked here: the link transforms follow from your DH table; "
                           "Step 4 checks their product."),
        Step(3, "", remark="nothing is checked here: the constant transforms depend on your frames; "
                           "Step 4 checks the position they give."),
        Step(4, "the position ${}^w\\boldsymbol{p}_e$ of the gripper in the world frame of Fig. 2",
             formulas=(Formula("p_e", r"${}^w\boldsymbol{p}_e(q_1, q_2, q_3, L)$, a 3×1 sympy Matrix",
                               ("q1", "q2", "q3", "L"), _ppr_position, (3, 1), _ppr_point),)),
        Step(5, "the area of the primary workspace for the exam's range of $q_3$, as a function of the "
                "prismatic limits and $L$",
             formulas=(Formula("area", r"the area $A(q_{1m}, q_{1M}, q_{2m}, q_{2M}, L)$, a sympy expression",
                               ("q_1m", "q_1M", "q_2m", "q_2M", "L"), _area, (), _area_point),)),
        Step(6, "the area of the workspace with the book's numeric data, and how far it reaches",
             groups=("area", "xmax", "ymin")),
    )},
    "ex4": {s.number: s for s in (
        Step(1, "the three transmission ratios as functions of the radii",
             formulas=tuple(Formula(name, what, ("r_m", "r_e", "r_l"), ref, (), _radii, assumptions="positive=True",
                                    misses=((_inverse(ref), "This is the inverse ratio: a reduction n is the "
                                                            "driven gear's radius over the driving one's, "
                                                            "n_me = r_e / r_m > 1 here."),))
                            for name, what, ref in (
                                ("n_me", r"$n_{me}$, motor to middle gear", _n_me),
                                ("n_el", r"$n_{el}$, middle to link gear", _n_el),
                                ("n", r"$n$, motor to link gear", _n)))),
        Step(2, "the link inertia that optimizes the torque transmission", groups=("J_l",)),
        Step(3, "the link acceleration with that inertia", groups=("ddtheta_l",)),
        Step(4, "the encoder's pulses per turn and the lines on its disc", groups=("N", "N_e")),
        Step(5, "the motor speed read by the encoder, in rad/s", groups=("dtheta_m_rad",)),
    )},
    "ex5": {s.number: s for s in (
        Step(1, "", remark="nothing is checked here: the frames are those of Fig. 7; the signs of "
                           "$\\boldsymbol{q}$ are read from the figure."),
        Step(2, "the direct kinematics ${}^0\\boldsymbol{T}_4(\\boldsymbol{q})$ from Table 1",
             formulas=(Formula("T04", r"${}^0\boldsymbol{T}_4(q_1, q_2, q_3, q_4, L)$, a 4×4 sympy Matrix",
                               ("q1", "q2", "q3", "q4", "L"), _t04, (4, 4), _rppr_q),)),
        Step(3, "one solution $\\boldsymbol{q}$ of the inverse kinematics in closed form (either branch)",
             formulas=(Formula("q", r"$\boldsymbol{q}(p_x, p_y, p_z, \alpha, L)$ = $(q_1, q_2, q_3, q_4)$, "
                               "a 4×1 sympy Matrix (checked through the forward kinematics at regular targets)",
                               ("p_x", "p_y", "p_z", "alpha", "L"), _target, (4, 1), _regular_target,
                               through=_task_of),)),
        Step(4, "the determinant of the Jacobian $J = \\partial\\boldsymbol{r}/\\partial\\boldsymbol{q}$ "
                "(the singularities are where it vanishes)",
             formulas=(Formula("det_J", r"$\det J(q_1, q_2, q_3, q_4, L)$, a sympy expression",
                               ("q1", "q2", "q3", "q4", "L"), _det_j, (), _rppr_q),)),
        Step(5, "the case and the solutions of each of the four targets",
             groups=tuple(f"{g}{k}" for k in range(1, 5) for g in ("kind", "q"))),
        Step(6, "the radius of the cylinder about $z_0$ whose outside is $WS_1(\\alpha)$",
             formulas=(Formula("radius", r"the radius $\rho(\alpha, L)$, a sympy expression", ("alpha", "L"), _ws1,
                               (), _ws1_point),)),
    )},
}


# ------------------------------------------------------------------ checking
@dataclasses.dataclass(frozen=True)
class FormulaVerdict:
    """The verdict on one formula: ``status`` (``"right"``, ``"wrong"``, ``"empty"``) and why."""

    name: str
    status: str
    message: str = ""


def _is_empty(value) -> bool:
    return value is ... or value is None or (isinstance(value, str) and not value.strip())


def _sympy_value(value, symbols: dict):
    import sympy as sp

    if isinstance(value, str):
        from sympy.parsing.sympy_parser import parse_expr
        return parse_expr(value, local_dict=dict(symbols))
    if isinstance(value, (list, tuple, np.ndarray)):
        return sp.Matrix(value)
    return sp.sympify(value)


def check_formula(formula: Formula, value, samples: int = FORMULA_SAMPLES, tol: float = FORMULA_TOL) -> FormulaVerdict:
    """Compare a student's expression with the package's at seeded sample points.

    ``value`` is a sympy expression or Matrix (or a list of expressions, or a
    string sympy can parse) in the symbols of ``formula``, named as the answer
    cell declares them. It is right when its shape is the formula's and, at
    each of ``samples`` points, every entry equals the package's within
    ``tol`` times the size of the package's value (at least 1).

    Examples
    --------
    >>> import sympy as sp
    >>> alpha, beta, gamma = sp.symbols("alpha beta gamma", real=True)
    >>> from robotics1.rotations import rot_x, rot_y, rot_z
    >>> f = STEPS["ex1"][1].formulas[0]
    >>> check_formula(f, rot_z(alpha) @ rot_x(beta) @ rot_y(gamma)).status
    'right'
    >>> check_formula(f, rot_y(gamma) @ rot_x(beta) @ rot_z(alpha)).status
    'wrong'
    """
    import sympy as sp

    if _is_empty(value):
        return FormulaVerdict(formula.name, "empty")
    by_name = {n: sp.Symbol(n) for n in formula.symbols}
    try:
        expr = _sympy_value(value, by_name)
    except (sp.SympifyError, SyntaxError, TypeError, ValueError) as err:
        return FormulaVerdict(formula.name, "wrong", f"not a sympy expression: {err}")
    shape = getattr(expr, "shape", ())
    want = formula.shape
    if formula.through is None and tuple(shape) != tuple(want) and not (
            len(want) == 2 and want[1] == 1 and tuple(shape) == (1, want[0])):
        return FormulaVerdict(formula.name, "wrong", f"expected shape {want or 'a scalar'}, got {shape or 'a scalar'}")
    free = {s.name: s for s in expr.free_symbols}
    unknown = sorted(set(free) - set(formula.symbols))
    if unknown:
        return FormulaVerdict(formula.name, "wrong", f"uses {', '.join(unknown)}; the symbols are "
                                                     f"{', '.join(formula.symbols)}")
    rng = np.random.default_rng(SAMPLE_SEED)
    refs = [formula.reference, *(f for f, _ in formula.misses)]
    worst = [0.0] * len(refs)
    for _ in range(samples):
        point = formula.point(rng)
        subs = {free[n]: point[n] for n in free}
        try:
            got = np.array(sp.N(expr.subs(subs) if subs else expr), dtype=complex)
        except (TypeError, ValueError):
            return FormulaVerdict(formula.name, "wrong", "does not evaluate to numbers")
        if np.max(np.abs(got.imag), initial=0.0) > tol:
            return FormulaVerdict(formula.name, "wrong", "complex values at some points")
        got = got.real
        if formula.through is not None:
            if got.size != math.prod(formula.shape):
                return FormulaVerdict(formula.name, "wrong", f"expected {math.prod(formula.shape)} values, "
                                                             f"got {got.size}")
            got = formula.through(got, point)
        for k, ref_of in enumerate(refs):
            ref = np.asarray(ref_of(point), dtype=float)
            if got.size != ref.size:
                if k == 0:
                    return FormulaVerdict(formula.name, "wrong", f"expected {ref.size} values, got {got.size}")
                worst[k] = math.inf
                continue
            gap = np.abs(np.reshape(got, ref.shape) - ref)
            worst[k] = max(worst[k], float(np.max(gap, initial=0.0)) / max(1.0, float(np.max(np.abs(ref)))))
    if worst[0] <= tol:
        return FormulaVerdict(formula.name, "right", f"equal to the package's at {samples} sample points")
    for (_, hint), w in zip(formula.misses, worst[1:]):
        if w <= tol:
            return FormulaVerdict(formula.name, "wrong", hint)
    return FormulaVerdict(formula.name, "wrong", "differs from the right result at sample values of the symbols "
                                                 "(an equivalent form would agree at every one)")


@dataclasses.dataclass(frozen=True)
class StepReport:
    """One step's verdict: the answer key's ``Report`` (``robotics1.exam.grading``) for its
    groups (or None) and one :class:`FormulaVerdict` per formula."""

    title: str
    report: object | None
    formulas: tuple[FormulaVerdict, ...] = ()

    @property
    def right(self) -> bool:
        """Every group and every formula of the step right."""
        return (self.report is None or self.report.right) and all(f.status == "right" for f in self.formulas)

    def text(self) -> str:
        """The verdict in words."""
        marks = {**MARKS, "empty": "(empty: replace the ... and run again)"}
        lines = [f"{self.title}: {'✔ all right' if self.right else 'not yet'}"]
        if self.report is not None:
            lines += self.report.text().split("\n")
        for f in self.formulas:
            lines.append(f"{f.name}: {marks[f.status]}" + (f" — {f.message}" if f.message and f.status == "wrong"
                                                          else ""))
        return "\n".join(lines)

    def _repr_markdown_(self) -> str:
        head, *rest = self.text().split("\n")
        return "\n\n".join([f"**{head}**", *rest])

    def __repr__(self) -> str:
        return self.text()


class Checker:
    """The checks of one exercise for one set of data (what a student notebook's check cells call).

    ``step(k, answer)`` grades step ``k`` of the chapter (``STEPS``),
    ``group(name, answer)`` one group of the answer key (the Practice
    notebooks); ``answer`` maps box keys and formula names to what the student
    typed (``...`` for nothing yet).
    """

    def __init__(self, exercise: str, data: dict | None = None):
        from .exam.grading import answer_key

        self.exercise = exercise
        self.key = answer_key(exercise, data)

    def step(self, number: int, answer: dict) -> StepReport:
        """The verdict on step ``number``'s answer."""
        step = STEPS[self.exercise][number]
        answer = dict(answer)
        report = None
        if step.groups:
            report = self.key.grade(dict(answer), groups=step.groups)   # grading.parse_typed reads each value
        verdicts = tuple(check_formula(f, answer.get(f.name, ...)) for f in step.formulas)
        return StepReport(f"Step {number}", report, verdicts)

    def group(self, name: str, answer: dict) -> StepReport:
        """The verdict on the boxes of the answer key's group ``name``."""
        report = self.key.grade(dict(answer), groups=(name,))
        return StepReport(self.key.group(name).title, report)


def checker(exercise: str, data: dict | None = None) -> Checker:
    """The :class:`Checker` of ``exercise`` for ``data`` (the exam's data when None)."""
    return Checker(exercise, data)


# ------------------------------------------------------------------ writing the notebooks
def _md(text: str, role: str) -> dict:
    import nbformat
    cell = nbformat.v4.new_markdown_cell(text)
    cell.metadata[ROLE] = role
    return cell


def _code(text: str, role: str) -> dict:
    import nbformat
    cell = nbformat.v4.new_code_cell(text)
    cell.metadata[ROLE] = role
    return cell


def _box_lines(boxes) -> list[str]:
    out = []
    for b in boxes:
        asked = b.asked or ("one of " + ", ".join(f"`{c}`" for c in b.choices) if b.choices else "a word")
        out.append(f"- `{b.key}`: {b.label} ({asked})")
    return out


def _answer_source(boxes=(), formulas=()) -> str:
    lines = []
    for f in formulas:
        names = " ".join(f.symbols)
        lines.append(f"{', '.join(f.symbols)} = sp.symbols({names!r}, {f.assumptions})")
    lines.append("answer = {")
    for b in boxes:
        lines.append(f"    {b.key!r}: ...,  # {b.asked or 'a word'}")
    for f in formulas:
        lines.append(f"    {f.name!r}: ...,  # a sympy expression of {', '.join(f.symbols)}")
    lines.append("}")
    return "\n".join(lines)


def _step_cells(exercise: str, step: Step, key) -> list:
    if not step.checked:
        return [_md(f"*Step {step.number}: {step.remark}*", "remark")]
    boxes = [b for g in key.groups if g.name in step.groups for b in g.boxes]
    lines = [f"**Your answer.** Find {step.find}. Replace each `...` in the cell below, run it, then run "
             "the check under it."]
    if boxes:
        lines += ["", "The boxes (a number is right within half a unit of the last decimal asked; every correct "
                      "alternative counts):", "", *_box_lines(boxes)]
    for f in step.formulas:
        lines += ["", f"`{f.name}`: {f.what}. Any equivalent form is right: it is compared with the package's "
                      "own result at sample values of the symbols."]
    return [_md("\n".join(lines), "ask"), _code(_answer_source(boxes, step.formulas), "answer"),
            _code(f"check.step({step.number}, answer)", "check")]


def notebook_name(source: str) -> str:
    """The student notebook's file name for a chapter (``exercise4``) or a Practice set (``seed-2``)."""
    stem = pathlib.PurePath(source).stem
    return f"practice-{stem}-student.ipynb" if stem.startswith("seed-") else f"{stem}-student.ipynb"


def _intro(what: str) -> str:
    return (f"*Student notebook of {what}.* Each step's solution is replaced by an answer cell to fill in and "
            "a check cell that says right or wrong (with a hint for the usual mistakes); the statement, the data "
            "and the figures are as in the book. Run the cells from the top, in JupyterLab with the book's "
            "package installed (`pip install -r requirements.txt -c constraints.txt && pip install -e .` in the "
            "book's repository): the checks compute the answers from the data with it, so no answer is written "
            "in this notebook. The solutions are in the book's chapter.")


def student_chapter(path) -> dict:
    """The student notebook (nbformat JSON, a dict) of the chapter at ``path``."""
    import nbformat

    from .exam.grading import answer_key

    nb = nbformat.read(str(path), as_version=4)
    exercise = "ex" + re.search(r"exercise(\d+)", pathlib.Path(path).stem).group(1)
    steps, key = STEPS[exercise], answer_key(exercise)
    cells = nb.cells
    first = next(i for i, c in enumerate(cells) if c.cell_type == "markdown" and STEP_HEADING.match(c.source))
    out = []
    for k, cell in enumerate(cells[:first]):
        cell = copy.deepcopy(cell)
        if cell.cell_type == "code":
            cell.execution_count = None
            for o in cell.get("outputs", []):
                if "execution_count" in o:
                    o["execution_count"] = None
        out.append(cell)
        if k == 0:
            out.append(_md(_intro(f"Exercise {exercise[-1]}"), "intro"))
    setup = ["import sympy as sp", "", "from robotics1.student import checker", "",
             f'check = checker("{exercise}")   # the exam\'s data']
    out.append(_code("\n".join(setup), "setup"))
    seen = []
    for cell in cells[first:]:
        m = STEP_HEADING.match(cell.source) if cell.cell_type == "markdown" else None
        if m:
            number = int(m.group(1))
            seen.append(number)
            out.append(copy.deepcopy(cell))
            out += _step_cells(exercise, steps[number], key)
    missing = sorted(set(steps) - set(seen))
    if missing:
        raise ValueError(f"Expected the steps {sorted(steps)} of {exercise} in {path}, got no heading for {missing}.")
    out.append(_md("*The end of the steps.* The animations, the Play sections and the Summary are in the book's "
                   "chapter, with the solutions.", "end"))
    nb.cells = out
    nb.metadata.pop("widgets", None)
    return nb


def student_practice(seed: int) -> dict:
    """The student notebook of the Practice set of ``seed``: per exercise its statement, data,
    statement figures (attached to the Markdown cells) and an answer and a check cell per group."""
    import base64
    import tempfile

    import nbformat

    from . import exam, variants

    variant, solutions, checks = variants.make(seed)
    with tempfile.TemporaryDirectory() as tmp:
        folder = pathlib.Path(tmp)
        figs = variants.figures(variant, solutions, folder)
        exercises = variants.build(variant, solutions, checks, figs)
        images = {f: base64.b64encode((folder / f).read_bytes()).decode() for f in figs.values()}
    nb = nbformat.v4.new_notebook()
    nb.metadata.update({"kernelspec": {"display_name": "Python 3 (ipykernel)", "language": "python",
                                       "name": "python3"}, "language_info": {"name": "python"}})
    cells = [_md(f"# Practice set {seed} — student notebook", "title"),
             _md(_intro(f"Practice set {seed}") + f" (The data are those of `./run variant --seed {seed}`.)",
                 "intro"),
             _code("import sympy as sp\n\nfrom robotics1.student import checker", "setup")]
    for ex, e in zip(exam.EXERCISES, exercises):
        data = variant["data"][ex]
        name = f"ex{e.number}"
        cells.append(_md(f"## Exercise {e.number} — {e.title}\n\n{e.statement}", "statement"))
        for role, f, caption in e.figures:
            if role == "statement":
                cell = _md(f"![{variants.ALT[f]}](attachment:{f})\n\n*{caption}*", "figure")
                cell["attachments"] = {f: {"image/png": images[f]}}
                cells.append(cell)
        cells.append(_code(f"{name} = checker({ex!r}, {json.dumps(data, ensure_ascii=False)})", "data"))
        for g in e.key.groups:      # the key variants.build made for these data
            cells.append(_md("\n".join([f"**{g.title}.** Replace each `...` below, run the cell, then the check "
                                        "under it (a number is right within half a unit of the last decimal "
                                        "asked; every correct alternative counts):", "", *_box_lines(g.boxes)]),
                             "ask"))
            cells.append(_code(_answer_source(g.boxes), "answer"))
            cells.append(_code(f"{name}.group({g.name!r}, answer)", "check"))
    cells.append(_md("*The end.* The solutions are on the book's Practice page of this set.", "end"))
    nb.cells = cells
    return nb


def write_all(out, book=None, seeds=None) -> list[pathlib.Path]:
    """Write every student notebook into ``out``: the chapters of ``book`` (default: the
    repository's ``book/``) and the Practice sets of ``seeds`` (default:
    ``robotics1.variants.PRACTICE_SEEDS``). Returns the files written."""
    import nbformat

    from .variants import PRACTICE_SEEDS

    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    book = pathlib.Path(book) if book else pathlib.Path(__file__).resolve().parents[2] / "book"
    written = []
    for path in sorted(book.glob("exercise*.ipynb")):
        nb = student_chapter(path)
        target = out / notebook_name(path.name)
        nbformat.write(nb, str(target))
        written.append(target)
    for seed in (PRACTICE_SEEDS if seeds is None else seeds):
        target = out / notebook_name(f"seed-{seed}")
        nbformat.write(student_practice(seed), str(target))
        written.append(target)
    return written


def main(argv=None, prog: str | None = None) -> int:
    """``robotics1 student``: write the student notebooks (``--out DIR``, default ``_build/student``)."""
    import argparse
    import sys
    import time

    ap = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("_build") / "student")
    ap.add_argument("--book", type=pathlib.Path, default=pathlib.Path("book"), help="the chapters' folder")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    written = write_all(args.out, args.book)
    print(f"{len(written)} student notebooks in {args.out} ({time.perf_counter() - t0:.1f} s)", file=sys.stderr)
    return 0
