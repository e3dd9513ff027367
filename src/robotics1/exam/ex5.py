r"""Exercise 5, specified: closed-form inverse kinematics of the RPPR robot, classified.

For the task target ``(p_x, p_y, p_z, alpha)`` the answer is the class of the
inverse problem (``regular``: two solutions; ``singular-single``: one, on the
singular cylinder; ``singular-infinite``: ``q1`` free on ``z_0``; ``none``)
with every solution, or what is fixed when ``q1`` is free. The exam asks it
for four targets (the data file's ``[ex5.targets]``).
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp

from ..printing import number_text
from ..models import rppr_robot as rppr
from .parse import as_float
from .grading import Alternative, Box, Group, degree_misses, equal, word
from .text import PageText
from .spec import Answer, Control, Datum, Exercise, Grid, hooks

#: the classes, in the order of the exam's cases (the package's own tuple)
KINDS = rppr.KINDS

#: what :func:`draw` draws besides the data's grids (the browser's ``draw.js`` reads it through
#: :mod:`robotics1.jsgen`): the classes of the two targets after the regular one (two of
#: ``others``, distinct), the orientation ``k pi / 6`` (``k`` in ``alpha``; in ``alpha_near``,
#: ``|alpha| <= pi/3``, for a target on or inside the cylinder), the direction ``k pi / 4``
#: (``k`` in ``turn``) and the fraction ``k / 5`` (``k`` in ``fifths``) of the radius of a target
#: inside it, and how far (in ``rho^2``, m^2) a regular target clears it
DRAW = {"others": ["singular-single", "singular-infinite", "none", "regular"], "alpha": (-5, 7), "alpha_near": (-2, 3),
        "alpha_step": 6, "turn": (-3, 5), "turn_step": 4, "fifths": (0, 5), "clearance": "1/2"}


def fk_rppr(q, L):
    """The task vector from Table 1: the product of the four DH matrices, written out
    (independent of the package's DH code)."""
    def A(alpha, a_, d_, theta):
        ca, sa, ct, st = math.cos(alpha), math.sin(alpha), math.cos(theta), math.sin(theta)
        return np.array([[ct, -st * ca, st * sa, a_ * ct], [st, ct * ca, -ct * sa, a_ * st],
                         [0, sa, ca, d_], [0, 0, 0, 1]])
    q1, q2, q3, q4 = q
    T = A(0, 0, 0, q1) @ A(math.pi / 2, 0, q2, 0) @ A(0, 0, q3, 0) @ A(0, L, 0, q4)
    return np.array([*T[:3, 3], q4])


def draw_target(rng, kind: str, L) -> dict:
    """A target of the class ``kind`` for the exact link length ``L``: on a 1/2 m grid, the
    orientation on a pi/6 grid, its position placed against the singular cylinder
    (:func:`robotics1.models.rppr_robot.ws1_radius`) as the class asks."""
    alpha = sp.pi * int(rng.integers(*DRAW["alpha"])) / DRAW["alpha_step"]
    c = rppr.ws1_radius(alpha, L)
    pz = SPEC.datum("p_z").grid.draw(rng)
    if kind == "singular-infinite":
        return dict(p_x="0", p_y="0", p_z=pz, alpha=str(sp.pi / 2 * int(rng.choice([-1, 1]))))
    if kind == "singular-single":
        while c == 0:
            alpha = sp.pi * int(rng.integers(*DRAW["alpha_near"])) / DRAW["alpha_step"]
            c = rppr.ws1_radius(alpha, L)
        t = sp.pi * int(rng.integers(*DRAW["turn"])) / DRAW["turn_step"]
        return dict(p_x=str(sp.nsimplify(c * sp.cos(t))), p_y=str(sp.nsimplify(c * sp.sin(t))), p_z=pz,
                    alpha=str(alpha))
    if kind == "none":          # strictly inside the cylinder of radius c >= L/2
        alpha = sp.pi * int(rng.integers(*DRAW["alpha_near"])) / DRAW["alpha_step"]
        c = rppr.ws1_radius(alpha, L)
        rho = c * sp.Rational(int(rng.integers(*DRAW["fifths"])), DRAW["fifths"][1])
        t = sp.pi * int(rng.integers(*DRAW["turn"])) / DRAW["turn_step"]
        return dict(p_x=str(sp.nsimplify(rho * sp.cos(t))), p_y=str(sp.nsimplify(rho * sp.sin(t))), p_z=pz,
                    alpha=str(alpha))
    while True:                 # regular: clear of the cylinder by more than 1/2 m in rho^2
        px, py = SPEC.datum("p_x").grid.draw(rng), SPEC.datum("p_y").grid.draw(rng)
        if sp.Rational(px) ** 2 + sp.Rational(py) ** 2 - c ** 2 > sp.Rational(DRAW["clearance"]):
            return dict(p_x=px, p_y=py, p_z=pz, alpha=str(alpha))


def draw(rng, edge: bool):
    """A link length and three targets: a regular one and two of the other classes (or regular)."""
    L = SPEC.datum("L").grid.draw(rng)
    kinds = ["regular"] + list(rng.choice(DRAW["others"], size=2, replace=False))
    targets = [draw_target(rng, kind, sp.Rational(L)) for kind in kinds]
    return dict(L=L, targets=targets), "targets drawn as: " + ", ".join(kinds)


def compute(L, p_x, p_y, p_z, alpha):
    """The answers, and the package's ``RPPRInverse``."""
    res = rppr.inverse_kinematics([float(v) for v in (p_x, p_y, p_z, alpha)], float(L))
    f = lambda v: float(v) + 0.0   # noqa: E731
    fixed = {k: f(v) for k, v in dict(res.fixed).items()} if res.kind == "singular-infinite" else {}
    return {"kind": res.kind, "solutions": [[f(v) for v in q] for q in res.solutions], "fixed": fixed,
            "margin": f(res.measure), "reason": res.reason}, res


#: the statement and each target's (:attr:`robotics1.exam.spec.Exercise.statement`)
STATEMENT = (
    "For the RPPR robot of Fig. 4 and Table 1 of the exam, with the task vector "
    "$\\boldsymbol{r} = (p_x, p_y, p_z, \\alpha)$ of "    # each component its own formula: a phone's line wraps between them
    "$p_x = q_3 \\sin q_1 + L\\cos q_1 \\cos q_4$, $p_y = -q_3\\cos q_1 + L \\sin q_1\\cos q_4$, "
    "$p_z = q_2 + L\\sin q_4$, $\\alpha = q_4$ and $L = <<L>>$ m, solve the inverse kinematics for <<targets>> "
    "[m, m, m, rad]: every solution, or the singular or empty case.")
TARGET_STATEMENT = "$\\boldsymbol{r}_{d<<k>>} = (<<p_x>>, <<p_y>>, <<p_z>>, <<alpha>>)$"


def texts(d: dict, a: dict, result, figs: dict):
    """This exercise's page text: :attr:`robotics1.exam.spec.Exercise.texts`."""
    e = PageText(5, "An RPPR spatial robot")
    d5, a5 = d, a
    lines = []
    for k, (t, a) in enumerate(zip(d5["targets"], a5), start=1):
        qs = ", ".join("$(" + ", ".join(number_text(v) for v in q) + ")$" for q in a["solutions"])
        what = {"regular": f"two regular solutions $q^+$, $q^-$: {qs}",
                "singular-single": f"singular, one solution ($q_3 = 0$, on the cylinder): {qs}",
                "singular-infinite": "singular with infinitely many solutions: $q_1$ free, " +
                                     ", ".join(f"${n[0]}_{n[1]} = {number_text(v)}$" for n, v in a["fixed"].items()),
                "none": "no solution: the target is inside the cylinder $p_x^2 + p_y^2 < L^2\\cos^2\\alpha$ "
                        "(outside the workspace)"}[a["kind"]]
        lines.append(f"- $\\boldsymbol{{r}}_{{d{k}}}$: {what}.")
    e.solution = ("$q_4 = \\alpha$, $q_2 = p_z - L\\sin\\alpha$, "
                  "$q_3 = \\pm\\sqrt{p_x^2 + p_y^2 - L^2\\cos^2\\alpha}$, "
                  "$q_1 = \\mathrm{ATAN2}\\{p_y L\\cos\\alpha + p_x q_3,\\ p_x L\\cos\\alpha - p_y q_3\\}$; "
                  "$q_3 = 0$ is singular. Units of $q$: [rad, m, m, rad].\n\n" + "\n".join(lines))
    e.figures = [("solution", figs["ex5"], "The targets seen from above, each with its singular cylinder "
                                          "of radius $L|\\cos\\alpha|$ (dashed); a hollow marker has no solution.")]
    return e


def check(d: dict, a: dict, result=None) -> list:
    """One target's answer verified by the written-out DH product (and least squares for ``none``)."""
    from scipy.optimize import least_squares

    from .parse import close

    L = as_float(d["L"])
    r_d = np.array([as_float(d[c]) for c in ("p_x", "p_y", "p_z", "alpha")])
    if a["kind"] in ("regular", "singular-single"):
        err = max(close(fk_rppr(q, L), r_d, 1e-9, "FK of the target") for q in a["solutions"])
        return [f"({a['kind']}): the DH product of each solution gives r_d to {err:.0e}"]
    if a["kind"] == "singular-infinite":
        f = a["fixed"]
        err = max(close(fk_rppr([q1, f["q2"], f["q3"], f["q4"]], L), r_d, 1e-9, "the family")
                  for q1 in np.linspace(-math.pi, math.pi, 9))
        return [f"(q1 free): 9 values of q1 all give r_d, to {err:.0e}"]
    best = min(np.linalg.norm(least_squares(lambda q: fk_rppr(q, L) - r_d, x0=x0).fun)
               for x0 in ([0, 0, 1, 0], [2, 1, -1, 1], [-2, 0, 0.5, -1]))
    assert best > 1e-3, f"least squares reached the target ({best})"
    return [f"(none): least squares from 3 starts stays {best:.3f} away"]


KINDS = ("regular", "singular-single", "singular-infinite", "none")

#: The hint for a case picked wrongly: (the right case, the case picked) -> the step to look at again
KIND_HINTS = {
    "regular": r"$q_3 = \pm\sqrt{p_x^2 + p_y^2 - L^2 \cos^2\alpha}$ is not zero here: two solutions, one per sign.",
    "singular-single": r"$p_x^2 + p_y^2 = L^2 \cos^2\alpha$ here: $q_3 = 0$, the two solutions coincide (singular).",
    "singular-infinite": r"The target is on $z_0$ and $\cos\alpha = 0$: $q_3 = 0$ and $q_1$ drops out of the task "
                         r"vector, any $q_1$ solves.",
    "none": r"$p_x^2 + p_y^2 < L^2 \cos^2\alpha$ here: $q_3^2$ would be negative, no solution (outside the workspace).",
}


#: The hints of this exercise's near misses other than a wrong case, by name (read by the Practice
#: pages' script too: :func:`robotics1.jsgen.grading_tables`).
HINTS = {
    "q2_sign": r"$q_2 = p_z - L \sin\alpha$: the last link rises by $L \sin q_4$.",
    "mixed": r"$q_1$ depends on the sign of $q_3$: take $q_1$ and $q_3$ of the same branch.",
}


def grading(d: dict, a: list, result) -> tuple:
    """This exercise's answer key (:func:`robotics1.exam.grading.answer_key`): per target its case
    and its joint values (either branch; ``free`` or ``none`` where that is the case), with the
    near misses of the usual mistakes."""
    L = as_float(d["L"])
    groups = []
    for k, (t, ak) in enumerate(zip(d["targets"], a), start=1):
        kind = ak["kind"]
        target = f"$\\boldsymbol{{r}}_{{d{k}}}$"
        groups.append(Group(f"kind{k}", f"{target}: case", (Box(f"kind{k}", f"{target}: case",
                                                              None, KINDS),),
                            (Alternative((word(f"kind{k}", kind),)),),
                            tuple(Alternative((word(f"kind{k}", other),), KIND_HINTS[kind])
                                  for other in KINDS if other != kind)))
        keys = tuple(f"q{j}{k}" for j in range(1, 5))
        units = ("rad", "m", "m", "rad")
        boxes = tuple(Box(q, f"$q_{j}$ [{u}] (or free, none)", 4)
                      for j, (q, u) in enumerate(zip(keys, units), start=1))
        ang = lambda vals: (equal(keys[:1], vals[:1], angle=True) + equal(keys[1:3], vals[1:3])   # noqa: E731
                            + equal(keys[3:], vals[3:], angle=True))
        misses = []
        if kind in ("regular", "singular-single"):
            right = tuple(Alternative(ang(q)) for q in ak["solutions"])
            alpha, p_z = as_float(t["alpha"]), as_float(t["p_z"])
            misses.append(Alternative(equal(keys[1:2], [p_z + L * math.sin(alpha)]), HINTS["q2_sign"]))
            if kind == "regular":
                (p1, _, p3, _), (m1, _, m3, _) = ak["solutions"]
                mixed = HINTS["mixed"]
                misses += [Alternative(equal(keys[:1], [p1], angle=True) + equal(keys[2:3], [m3]), mixed),
                           Alternative(equal(keys[:1], [m1], angle=True) + equal(keys[2:3], [p3]), mixed)]
            misses += degree_misses(right, {keys[0], keys[3]})
        elif kind == "singular-infinite":
            f = ak["fixed"]
            right = (Alternative((word(keys[0], "free"),) + equal(keys[1:3], [f["q2"], f["q3"]])
                                 + equal(keys[3:], [f["q4"]], angle=True)),)
        else:
            right = (Alternative(tuple(word(q, "none") for q in keys)),)
        misses += [Alternative((word(keys[0], w),), KIND_HINTS[kind])
                   for w in ("free", "none") if not any(c.value == w for c in right[0].conditions)]
        groups.append(Group(f"q{k}", f"{target}: $\\boldsymbol{{q}}$", boxes, right, tuple(misses)))
    return tuple(groups)


SPEC = Exercise(
    key="ex5",
    statement=STATEMENT,
    target_statement=TARGET_STATEMENT,
    title="Closed-form inverse kinematics and singularities of an RPPR robot",
    data=(
        Datum("L", "the last link's length", "m", "L", assume="> 0", grid=Grid(0.5, 2.0, 0.25)),
        Datum("p_x", "the target's x", "m", "p_x", grid=Grid(-3, 3, 0.5)),
        Datum("p_y", "the target's y", "m", "p_y", grid=Grid(-3, 3, 0.5)),
        Datum("p_z", "the target's z", "m", "p_z", grid=Grid(0, 5, 0.5)),
        Datum("alpha", "the target's orientation angle", "rad", r"\alpha"),
    ),
    answers=(
        Answer("kind", "the class of the inverse problem (" + ", ".join(KINDS) + ")"),
        Answer("solutions", "every solution q = (q1, q2, q3, q4)", "rad, m, m, rad", r"\mathbf{q}"),
        Answer("fixed", "what is fixed when q1 is free (singular-infinite)", "m, m, rad"),
    ),
    controls=(
        Control("p_x", "p_x [m]", lo=-3, hi=3, step=0.05, datum="p_x"),
        Control("p_y", "p_y [m]", lo=-3, hi=3, step=0.05, datum="p_y"),
        Control("p_z", "p_z [m]", lo=0, hi=5, step=0.05, datum="p_z"),
        Control("alpha_d", "alpha [rad]", lo=-math.pi, hi=math.pi, step=math.pi / 24, datum="alpha"),
        Control("L_len", "L [m]", lo=0.5, hi=2.5, step=0.1, datum="L"),
    ),
    **hooks(globals()),
    exam_target="r_d1",
    package_names={"r_d[0]": "p_x", "r_d[1]": "p_y", "r_d[2]": "p_z", "r_d[3]": "alpha",
                   "r_d": "(p_x, p_y, p_z, alpha)"},
)
