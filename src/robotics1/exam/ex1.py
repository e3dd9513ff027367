r"""Exercise 1, specified: ZXY Euler angles and an axis-angle rotation, then YXY RPY angles.

``R_i`` from ZXY Euler angles (moving axes), ``R_f`` from axis-angle (the
axis normalised), ``R_if = R_i^T R_f`` and its YXY RPY angles (fixed axes)
with their case. For a singular ``R_if`` (``sigma = |sin chi| = 0``) the
solutions are empty and ``fixed`` gives the middle angle and the fixed
combination of the outer two.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp

from ..printing import matrix_latex, number_text
from ..rotations import SEQUENCES, euler_from_rotation, rotation_from_axis_angle, rotation_from_euler
from ..rotations import scipy_sequence
from .parse import as_float
from .grading import Alternative, Box, Group, combination, degree_misses, equal, matrix_group, value_box, word
from .text import PageText, fill
from .spec import Answer, Control, Datum, Exercise, hooks

#: the edge cases a practice variant may get
EDGE_CASES = ("chi = 0", "chi = pi", "theta = pi")

#: what :func:`draw` draws from (the browser's ``draw.js`` reads this table, through
#: :mod:`robotics1.jsgen`): the Euler angles ``k pi / 12`` for ``k`` in ``[-11, 12)``, the
#: rotation angle ``k pi / 12`` for ``k`` in ``[1, 12)``, the axis's components in ``[-2, 3)``
DRAW = {"angle": {"lo": -11, "hi": 12, "step": 12}, "theta": {"lo": 1, "hi": 12, "step": 12},
        "axis": {"lo": -2, "hi": 3}, "edge_cases": list(EDGE_CASES)}

#: the JSON field of the fixed combination of a singular case, by the package's name of it
COMBINATION_FIELD = {"sum": "phi + psi", "difference": "phi - psi"}


_THETA = (DRAW["theta"]["lo"], DRAW["theta"]["hi"], DRAW["theta"]["step"])


def angle_on_grid(rng, lo=DRAW["angle"]["lo"], hi=DRAW["angle"]["hi"], step=DRAW["angle"]["step"],
                  nonzero=False) -> str:
    """``k pi / step`` as an exact string, ``k`` drawn in ``[lo, hi)`` (drawn again while 0 if ``nonzero``)."""
    while True:
        k = int(rng.integers(lo, hi))
        if k or not nonzero:
            return str(sp.pi * k / step)


def _axis(rng) -> str:
    while True:
        v = rng.integers(DRAW["axis"]["lo"], DRAW["axis"]["hi"], size=3)
        if any(v):
            return ", ".join(str(int(c)) for c in v)


def draw(rng, edge: bool):
    """New data: angles on a pi/12 grid, an axis of small integers; an edge case if ``edge``."""
    if edge:
        which = EDGE_CASES[int(rng.integers(3))]
        gamma, theta = angle_on_grid(rng, nonzero=True), angle_on_grid(rng, *_THETA, nonzero=True)
        sign = int(rng.choice([-1, 1]))
        if which == "chi = 0":      # R_i = Ry(gamma), R_f about +-y_w: R_if = Ry(.)
            return dict(alpha="0", beta="0", gamma=gamma, axis=f"0, {sign}, 0", theta=theta), f"edge case: {which}"
        if which == "chi = pi":     # R_i = Rx(pi) Ry(gamma), R_f = Ry(.): R_if = Ry(.) Rx(pi) Ry(.)
            return dict(alpha="0", beta="pi", gamma=gamma, axis=f"0, {sign}, 0", theta=theta), f"edge case: {which}"
        return (dict(alpha=angle_on_grid(rng), beta=angle_on_grid(rng), gamma=angle_on_grid(rng), axis=_axis(rng),
                     theta="pi"), f"edge case: {which}")
    return dict(alpha=angle_on_grid(rng), beta=angle_on_grid(rng), gamma=angle_on_grid(rng), axis=_axis(rng),
                theta=angle_on_grid(rng, *_THETA, nonzero=True)), None


def _matrix(M) -> list:
    return (np.asarray(M, dtype=float) + 0.0).tolist()


def compute(alpha, beta, gamma, axis, theta):
    """Every answer, and the package's result of the inverse problem (``RPYSolution``)."""
    r = np.array([float(c) for c in axis])
    # scaled by a power of 2 first (exact): the norm of a huge axis (1e300) would
    # overflow and that of a tiny one (1e-300) underflow to 0
    r = np.ldexp(r, -math.frexp(float(np.max(np.abs(r))))[1])
    r = r / np.linalg.norm(r)
    R_i = rotation_from_euler("ZXY", tuple(float(v) for v in (alpha, beta, gamma)), axes="moving")
    R_f = rotation_from_axis_angle(r, float(theta))
    R_if = R_i.T @ R_f
    sol = euler_from_rotation(R_if, "YXY", axes="fixed")
    f = lambda v: float(v) + 0.0   # noqa: E731
    out = {"R_i": _matrix(R_i), "R_f": _matrix(R_f), "R_if": _matrix(R_if), "kind": sol.kind,
           "sigma": f(sol.measure), "solutions": [[f(a) for a in s] for s in sol.solutions],
           "axis_unit": [f(c) for c in r]}
    if sol.kind == "singular":
        out["fixed"] = {"chi": f(sol.middle), COMBINATION_FIELD[sol.combination]: f(sol.value)}
    return out, sol


def check(d: dict, a: dict, solution) -> list:
    """The answers verified by scipy's ``Rotation`` (independent of the package)."""
    from scipy.spatial.transform import Rotation

    from .parse import close

    ang = [as_float(d[k]) for k in ("alpha", "beta", "gamma")]
    axis = np.array([as_float(c) for c in str(d["axis"]).split(",")])
    R_i = Rotation.from_euler("ZXY", ang).as_matrix()              # scipy: upper case = intrinsic (moving)
    R_f = Rotation.from_rotvec(axis / np.linalg.norm(axis) * as_float(d["theta"])).as_matrix()
    R_if = R_i.T @ R_f
    worst = max(close(a["R_i"], R_i, 1e-12, "R_i"), close(a["R_f"], R_f, 1e-12, "R_f"),
                close(a["R_if"], R_if, 1e-12, "R_if"))
    done = [f"R_i, R_f, R_if equal scipy's Rotation (ZXY intrinsic, rotation vector) to {worst:.0e}"]
    sigma = math.hypot(R_if[1, 0], R_if[1, 2])
    if a["kind"] == "regular":
        assert sigma > 1e-9 and len(a["solutions"]) == 2
        errs = []
        for triple in a["solutions"]:
            errs.append(close(Rotation.from_euler("yxy", triple).as_matrix(), R_if, 1e-10, "YXY solution"))
            errs.append(close(R_i @ Rotation.from_euler("yxy", triple).as_matrix() @ R_f.T, np.eye(3), 1e-10,
                              "R_i R_if(solution) R_f^T"))
        done.append(f"both YXY triples rebuild R_if with scipy (extrinsic yxy) and R_i R_if R_f^T = I, "
                    f"to {max(errs):.0e}")
    else:
        assert sigma < 1e-9, f"singular answer but sigma = {sigma}"
        field = COMBINATION_FIELD[solution.combination]
        chi, value, plus = a["fixed"]["chi"], a["fixed"][field], solution.combination == "sum"
        errs = []
        for t in np.linspace(-3, 3, 7):
            third = value - t if plus else t - value
            errs.append(close(Rotation.from_euler("yxy", [t, chi, third]).as_matrix(), R_if, 1e-10,
                              "singular family"))
        done.append(f"sigma from the matrix is {sigma:.1e}: singular; 7 members of the family "
                    f"({field} = {value:.4f}) rebuild R_if to {max(errs):.0e}")
    return done

#: the statement (:attr:`robotics1.exam.spec.Exercise.statement`)
STATEMENT = (
    "The end-effector of a robot has an initial orientation given by the ZXY Euler angles "
    "$(\\alpha, \\beta, \\gamma) = (<<alpha>>, <<beta>>, <<gamma>>)$ [rad] "
    "and must reach the final orientation given by the axis-angle pair $(\\boldsymbol{r}, \\theta)$, with "
    "$\\boldsymbol{r}$ along $(<<axis>>)$ (normalise it) and "
    "$\\theta = <<theta>>$ rad. Find the rotation matrix $\\boldsymbol{R}_{if}$ between the two "
    "orientations and represent it by the RPY-type angles $(\\phi, \\chi, \\psi)$ about the fixed axes YXY "
    "(all the solutions, or what is left when they are infinitely many).")


def texts(d: dict, a: dict, result, figs: dict):
    """This exercise's page text: :attr:`robotics1.exam.spec.Exercise.texts`."""
    e = PageText(1, "Orientation")
    a1 = a
    sol = [f"$\\boldsymbol{{R}}_i = \\boldsymbol{{R}}_z(\\alpha)\\boldsymbol{{R}}_x(\\beta)\\boldsymbol{{R}}_y(\\gamma) = "
           f"{matrix_latex(a1['R_i'])}$, and with the unit axis "
           f"$\\boldsymbol{{r}} = ({', '.join(number_text(c) for c in a1['axis_unit'])})$, Rodrigues' formula gives "
           f"$\\boldsymbol{{R}}_f = {matrix_latex(a1['R_f'])}$.",
           f"$\\boldsymbol{{R}}_{{if}} = \\boldsymbol{{R}}_i^T \\boldsymbol{{R}}_f = {matrix_latex(a1['R_if'])}$, "
           f"$\\sigma = \\sqrt{{R_{{21}}^2 + R_{{23}}^2}} = |\\sin\\chi| = {number_text(a1['sigma'])}$."]
    if a1["kind"] == "regular":
        (p1, c1, s1), (p2, c2, s2) = a1["solutions"]
        sol.append("Regular ($\\sigma \\neq 0$): two solutions, "
                   f"$(\\phi^+, \\chi^+, \\psi^+) = ({number_text(p1)}, {number_text(c1)}, {number_text(s1)})$ and "
                   f"$(\\phi^-, \\chi^-, \\psi^-) = ({number_text(p2)}, {number_text(c2)}, {number_text(s2)})$ rad, with "
                   "$\\chi^\\pm = \\mathrm{ATAN2}\\{\\pm\\sigma, R_{22}\\}$, "
                   "$\\phi^\\pm = \\mathrm{ATAN2}\\{\\pm R_{21}, \\mp R_{23}\\}$, "
                   "$\\psi^\\pm = \\mathrm{ATAN2}\\{\\pm R_{12}, \\pm R_{32}\\}$.")
    else:
        rpy = result             # the package's RPYSolution: the fixed combination
        chi, value, plus = float(rpy.middle), float(rpy.value), rpy.combination == "sum"
        tex_comb = "\\phi + \\psi" if plus else "\\phi - \\psi"
        family = (f"{number_text(value)} - \\phi" if plus
                  else f"\\phi {'-' if value >= 0 else '+'} {number_text(abs(value))}")
        sol.append(f"Singular ($\\sigma = 0$, $\\chi = {number_text(chi)}$): infinitely many solutions; only "
                   f"${tex_comb} = {number_text(value)}$ rad is fixed: any $\\phi$ with $\\psi = {family}$ "
                   "rebuilds $\\boldsymbol{R}_{if}$.")
    e.solution = "\n\n".join(sol)
    e.figures = [("solution", figs["ex1"], "$RF_i$ (thin) and $RF_f$ (thick) in the world frame (grey).")]
    return e


_ROWS = (("1", "one solution"), ("2", "the other solution"))
_TRIPLE = ("phi", "chi", "psi")


def _triples(R) -> list:
    """The YXY triples of a (wrong) matrix, as a mistake would give them (two, or one of a singular case)."""
    sol = euler_from_rotation(np.asarray(R, dtype=float), "YXY", axes="fixed")
    if sol.kind == "regular":
        return [[float(v) for v in t] for t in sol.solutions]
    return []


def _rows_hold(angles: list) -> tuple:
    """Conditions: row k of the boxes holds ``angles[k]`` (a triple)."""
    return tuple(c for (n, _), t in zip(_ROWS, angles)
                 for c in equal([f"{a}{n}" for a in _TRIPLE], t, angle=True))


#: The hints of this exercise's near misses, by name (the Practice pages' script reads them:
#: :func:`robotics1.jsgen.grading_tables`); ``<<name>>`` is filled by :func:`robotics1.exam.text.fill`.
HINTS = {
    "transposed": r"This is $\boldsymbol{R}_{if}^T = \boldsymbol{R}_f^T \boldsymbol{R}_i$: the relative rotation is "
                  r"$\boldsymbol{R}_{if} = \boldsymbol{R}_i^T \boldsymbol{R}_f$, the transpose of $\boldsymbol{R}_i$ on the left.",
    "world": r"This is $\boldsymbol{R}_f \boldsymbol{R}_i^T$, the rotation from $RF_i$ to $RF_f$ seen in the world "
             r"frame; $\boldsymbol{R}_{if} = \boldsymbol{R}_i^T \boldsymbol{R}_f$ is the same rotation seen in $RF_i$.",
    "no_transpose": r"$\boldsymbol{R}_i \boldsymbol{R}_f$: the transpose of $\boldsymbol{R}_i$ is missing, "
                    r"$\boldsymbol{R}_{if} = \boldsymbol{R}_i^T \boldsymbol{R}_f$.",
    "fixed_axes": r"ZXY Euler angles turn about the moving axes: $\boldsymbol{R}_i = \boldsymbol{R}_z(\alpha) "
                  r"\boldsymbol{R}_x(\beta) \boldsymbol{R}_y(\gamma)$ (post-multiplied), not about the fixed ones.",
    "sigma_sign": r"$\sigma = |\sin\chi| = \sqrt{R_{21}^2 + R_{23}^2} \geq 0$.",
    "same_solution": r"Both rows hold the same solution: the other one has $\chi$ of the opposite sign.",
    "mixed": r"$\phi$, $\chi$ and $\psi$ come from different solutions: the sign taken for $\sigma$ in "
             r"$\chi = \mathrm{ATAN2}\{\pm\sigma, R_{22}\}$ fixes the signs in $\phi$ and $\psi$ too.",
    "atan2_order": r"ATAN2 takes the sine first: $\chi = \mathrm{ATAN2}\{\pm\sigma, R_{22}\}$.",
    "other_matrix": "The angles of another matrix. <<hint>>",
    "combination": "For $\\chi = <<chi>>$ only $<<fixed>>$ is fixed, not $<<other>>$: write "
                   "$\\boldsymbol{R}_{if}$ with $\\sin\\chi = 0$ and read the combination of the outer angles from it.",
}
#: The wrong matrices whose near misses the key holds, in order (each its hint's name)
WRONG_R = ("transposed", "world", "no_transpose", "fixed_axes")


def grading(d: dict, a: dict, result) -> tuple:
    """This exercise's answer key (:func:`robotics1.exam.grading.answer_key`): the whole of
    ``R_if``, sigma, and both YXY triples in either order (a singular case: any member of
    the family, or "free" and the fixed combination), with the near misses of the usual mistakes."""
    R_i, R_f, R_if = (np.array(a[k]) for k in ("R_i", "R_f", "R_if"))
    ang = [as_float(d[k]) for k in ("alpha", "beta", "gamma")]
    R_i_fixed = rotation_from_euler("ZXY", tuple(ang), axes="fixed")
    wrong_R = list(zip((R_if.T, R_f @ R_i.T, R_i @ R_f, R_i_fixed.T @ R_f), (HINTS[k] for k in WRONG_R)))
    mat = matrix_group("R_if", r"$\boldsymbol{R}_{if}$", r"\boldsymbol{R}_{if}", R_if, 3, 3, wrong_R)
    sigma = Group("sigma", r"$\sigma$", (Box("sigma", r"$\sigma = |\sin\chi|$"),),
                  (Alternative((value_box("sigma", a["sigma"]),)),),
                  (Alternative((value_box("sigma", -a["sigma"]),), HINTS["sigma_sign"]),))
    boxes = tuple(Box(f"{n}{k}", f"${{\\{n}}}$ of {what} [rad]") for k, what in _ROWS
                  for n in _TRIPLE)
    misses = []
    if a["kind"] == "regular":
        plus, minus = a["solutions"]
        right = (Alternative(_rows_hold([plus, minus])), Alternative(_rows_hold([minus, plus])))
        misses += [Alternative(_rows_hold([plus, plus]), HINTS["same_solution"]),
                   Alternative(_rows_hold([minus, minus]), HINTS["same_solution"])]
        for k, _ in _ROWS:
            for s, t in ((plus, minus), (minus, plus)):
                for mix in ((t[0], s[1], s[2]), (s[0], s[1], t[2]), (t[0], s[1], t[2])):
                    misses.append(Alternative(equal([f"{n}{k}" for n in _TRIPLE], mix, angle=True), HINTS["mixed"]))
            swapped = math.atan2(R_if[1, 1], a["sigma"])
            misses.append(Alternative((value_box(f"chi{k}", swapped, angle=True),), HINTS["atan2_order"]))
        for M, hint in wrong_R:
            for t in _triples(M):
                for k, _ in _ROWS:
                    misses.append(Alternative(equal([f"{n}{k}" for n in _TRIPLE], t, angle=True),
                                              fill(HINTS["other_matrix"], {"hint": hint})))
        misses += degree_misses(right, {b.key for b in boxes})
    else:
        rpy = result
        chi, value, plus = float(rpy.middle), float(rpy.value), rpy.combination == "sum"
        sign = 1 if plus else -1
        family = lambda k: (value_box(f"chi{k}", chi, angle=True),   # noqa: E731
                            combination({f"phi{k}": 1, f"psi{k}": sign}, value, angle=True))
        free = lambda k: (value_box(f"chi{k}", chi, angle=True), word(f"phi{k}", "free"),   # noqa: E731
                          value_box(f"psi{k}", value, angle=True))
        right = tuple(Alternative(r1 + r2) for r1 in (family("1"), free("1")) for r2 in (family("2"), free("2")))
        fixed, other = ("\\phi + \\psi", "\\phi - \\psi") if plus else ("\\phi - \\psi", "\\phi + \\psi")
        hint = fill(HINTS["combination"], {"chi": number_text(chi), "fixed": fixed, "other": other})
        for k, _ in _ROWS:
            misses.append(Alternative((value_box(f"chi{k}", chi, angle=True),
                                       combination({f"phi{k}": 1, f"psi{k}": -sign}, value, angle=True)), hint))
    angles = Group("angles", r"$(\phi, \chi, \psi)$", boxes, right, tuple(misses))
    return (mat, sigma, angles)


_ANGLE = dict(lo=-math.pi, hi=math.pi, step=math.pi / 36)

SPEC = Exercise(
    key="ex1",
    statement=STATEMENT,
    title="Orientation: ZXY Euler angles, axis-angle, YXY RPY angles",
    data=(
        Datum("alpha", "the first ZXY Euler angle (about z)", "rad", r"\alpha"),
        Datum("beta", "the second ZXY Euler angle (about the new x)", "rad", r"\beta"),
        Datum("gamma", "the third ZXY Euler angle (about the new y)", "rad", r"\gamma"),
        Datum("axis", "the rotation axis of R_f (normalised)", "", r"\mathbf{r}", assume="nonzero", size=3),
        Datum("theta", "the rotation angle of R_f", "rad", r"\theta"),
    ),
    answers=(
        Answer("R_i", "the initial orientation, from the ZXY Euler angles", "", r"\mathbf{R}_i"),
        Answer("R_f", "the final orientation, from axis-angle", "", r"\mathbf{R}_f"),
        Answer("R_if", "the relative rotation R_i^T R_f", "", r"\mathbf{R}_{if}"),
        Answer("kind", "regular or singular (the YXY inverse problem)"),
        Answer("sigma", "|sin chi|, the distance from the singularity", "", r"\sigma"),
        Answer("solutions", "the YXY RPY angles (phi, chi, psi)", "rad", r"(\varphi, \chi, \psi)"),
    ),
    controls=(
        Control("convention", "sequence", "dropdown", start=("YXY", "fixed"),
                options=tuple((f"{seq} about {axes} axes ({scipy_sequence(seq, axes)!r} in scipy)", (seq, axes))
                              for axes in ("moving", "fixed") for seq in SEQUENCES)),
        Control("a1", "1st angle", **_ANGLE),
        Control("a2", "2nd angle", **_ANGLE),
        Control("a3", "3rd angle", **_ANGLE),
    ),
    **hooks(globals()),
    package_names={"angles[0]": "alpha", "angles[1]": "beta", "angles[2]": "gamma", "angles": "alpha, beta, gamma",
                   "r": "axis", "R": "axis"},
)
