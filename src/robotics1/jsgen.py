"""Generate the JavaScript of the book's live widgets from the package's sympy expressions.

    python -m robotics1.jsgen OUT.js    # write the generated module
    python -m robotics1.jsgen --check   # generate, and say how many functions

The static book has no kernel, so its "Play" sections compute in the
browser. The formulas are not typed a second time in JavaScript: each one is
built here from the package's own functions called on sympy symbols (the
same definitions the notebooks evaluate on numbers), then printed with
sympy's JavaScript code printer (``sympy.printing.jscode``) after common
subexpression elimination. The classification tolerances are read from the
package (its named defaults), not copied.

The result is one script that defines ``window.R1GEN`` (an object of plain
functions, each returning numbers or nested arrays of numbers) and
``window.R1GEN.specs`` (the controls of each widget: labels, units, ranges,
steps, from the exercise's specification, see :func:`widget_specs`).
It is a build product: ``_ext/robotics1_live.py`` writes it into the built
book's ``_static/play/generated/`` on every build; nothing generated is
committed. ``tests/test_jsgen.py`` evaluates it in Node and compares every
function with the package.
"""

from __future__ import annotations

import contextlib
import hashlib
import inspect
import json
import pathlib
import sys

try:                      # the cache's lock between processes (POSIX; elsewhere none is needed
    import fcntl          # by a single build)
except ImportError:       # pragma: no cover
    fcntl = None

import sympy as sp
from sympy.printing.jscode import JavascriptCodePrinter

from robotics1 import exam, rotations
from robotics1.exam import ex1, ex3
from robotics1 import transmission as tr
from robotics1.models import gear_train, ppr_robot, rolling_cylinder
from robotics1.models import rppr_robot as rppr

#: where :func:`generate_cached` keeps the module by default, from the working directory
#: (the book's build folder, gitignored; ./run works from the repository's root)
CACHE = pathlib.Path("_build") / ".cache" / "jsgen"


# --------------------------------------------------------------------------- #
# printing
# --------------------------------------------------------------------------- #
class _Printer(JavascriptCodePrinter):
    """jscode with full float precision and integer powers as products."""

    def __init__(self):
        super().__init__({"precision": 17})

    def _print_Pow(self, expr):
        base, exp = expr.args
        if exp.is_Integer and 2 <= int(exp) <= 3:
            b = self.parenthesize(base, 100)
            return "(" + "*".join([b] * int(exp)) + ")"   # parenthesized: it may sit in a denominator
        if exp == -1:
            return f"(1/{self.parenthesize(base, 100)})"
        return super()._print_Pow(expr)


    def _print_Hypot(self, expr):
        return f"Math.hypot({', '.join(self._print(a) for a in expr.args)})"


class Hypot(sp.Function):
    """``sqrt(x^2 + y^2)`` as ``math.hypot`` computes it (printed ``Math.hypot``),
    where the package uses ``math.hypot`` (no overflow, one rounding)."""

    nargs = 2

    def _eval_rewrite_as_sqrt(self, x, y, **kwargs):
        return sp.sqrt(x**2 + y**2)


_PRINTER = _Printer()


def _flatten(value, out: list):
    """Leaves of a nested structure of dicts, lists, Matrices and expressions."""
    if isinstance(value, dict):
        return {k: _flatten(v, out) for k, v in value.items()}
    if isinstance(value, sp.MatrixBase):
        return [[_flatten(value[i, j], out) for j in range(value.cols)] for i in range(value.rows)]
    if isinstance(value, (list, tuple)):
        return [_flatten(v, out) for v in value]
    out.append(sp.sympify(value))
    return len(out) - 1


def _render(shape, names: list[str]) -> str:
    if isinstance(shape, dict):
        return "{" + ", ".join(f"{json.dumps(k)}: {_render(v, names)}" for k, v in shape.items()) + "}"
    if isinstance(shape, list):
        return "[" + ", ".join(_render(v, names) for v in shape) + "]"
    return names[shape]


def js_function(name: str, args, value) -> str:
    """``name: function(args) {...}``: the nested structure ``value`` of sympy
    expressions in the symbols ``args``, with common subexpressions shared."""
    leaves: list = []
    shape = _flatten(value, leaves)
    arg_names = [f"a{i}" for i in range(len(args))]
    rename = {s: sp.Symbol(n) for s, n in zip(args, arg_names)}
    leaves = [e.xreplace(rename) for e in leaves]
    free = set().union(*(e.free_symbols for e in leaves)) - set(rename.values())
    if free:
        raise ValueError(f"Expected {name} to depend only on its arguments {list(args)}, "
                         f"got free symbols {sorted(map(str, free))}.")
    subs, reduced = sp.cse(leaves, symbols=sp.numbered_symbols("t"), optimizations="basic")
    lines = [f"  const {s} = {_PRINTER.doprint(e)};" for s, e in subs]
    outs = []
    for k, e in enumerate(reduced):
        lines.append(f"  const o{k} = {_PRINTER.doprint(e)};")
        outs.append(f"o{k}")
    body = "\n".join(lines)
    return (f"{json.dumps(name)}: function ({', '.join(arg_names)}) {{\n"
            f"  // arguments: {', '.join(map(str, args))}\n{body}\n  return {_render(shape, outs)};\n}}")


def _default(func, name: str):
    """The default of a keyword argument of a package function (its named tolerance)."""
    return inspect.signature(func).parameters[name].default


# --------------------------------------------------------------------------- #
# the chapters' models, as sympy expressions of the package
# --------------------------------------------------------------------------- #
def ex1_functions() -> tuple[list[str], dict]:
    """Exercise 1: R of every sequence about moving and fixed axes, and the
    inverse formulas of the two canonical sequences per branch."""
    a, b, c = sp.symbols("a b c", real=True)
    out = []
    for axes in ("moving", "fixed"):
        for seq in rotations.SEQUENCES:
            R = rotations.rotation_from_euler(seq, (a, b, c), axes=axes)
            out.append(js_function(f"R_{seq}_{axes}", (a, b, c), R))
    # Axis-angle forward (Rodrigues), from the package.
    rx, ry, rz, th = sp.symbols("r_x r_y r_z theta", real=True)
    out.append(js_function("R_axis_angle", (rx, ry, rz, th),
                           rotations.rotation_from_axis_angle((rx, ry, rz), th)))
    out += euler_branches()
    out.append(axis_angle_quantities())
    consts = {"SINGULAR_TOL": _default(rotations.euler_from_rotation, "tol"),
              # the answers' field of a singular case's fixed combination (robotics1.exam.ex1)
              "EX1_COMBINATION_FIELD": dict(ex1.COMBINATION_FIELD),
              "CHECK_TOL": _default(rotations.euler_from_rotation, "check_tol"),
              "SEQUENCES": list(rotations.SEQUENCES),
              # the texts of EulerSolution.describe and AxisAngleSolution.describe (templates)
              "EULER_TEXTS": dict(rotations.EulerSolution.TEXTS),
              "AXIS_ANGLE_TEXTS": dict(rotations.AxisAngleSolution.TEXTS),
              # how the inverse relabels each sequence, and the middle angle at its singularity:
              # the package's own table (rotations.euler_relabeling)
              "EULER_RELABEL": {f"{seq} {axes}": {**(t := rotations.euler_relabeling(seq, axes)),
                                                  "perm": list(t["perm"])}
                                for axes in ("moving", "fixed") for seq in rotations.SEQUENCES}}
    return out, consts


def euler_branches() -> list[str]:
    """The inverse formulas of :func:`robotics1.rotations.euler_from_rotation`
    for its two canonical sequences, per branch (sign of the square root).

    The package relabels any sequence (i, j, k) to XYX (proper Euler) or XYZ
    (Tait-Bryan) by a permutation ``M = P^T R P`` and solves that one; these
    are the formulas of its Notes section, in the entries ``m_rc`` of ``M``:
    the regularity measure ``sigma``, the sum and difference of the outer
    angles that stay defined at the singularity (``S``, ``D``), and the
    triple of each sign. The browser does the relabelling and picks the
    branch with the package's ``SINGULAR_TOL``. Each generated function is
    checked against the package for all 24 conventions (tests/test_jsgen.py).
    """
    m = sp.Matrix(3, 3, sp.symbols("m0:9", real=True))
    out = []
    sigma = sp.sqrt(m[0, 1]**2 + m[0, 2]**2)        # |sin b|, R_x(a) R_y(b) R_x(c)
    proper = {"sigma": sigma, "use_sum": m[0, 0],
              "S": sp.atan2(m[2, 1] - m[1, 2], m[1, 1] + m[2, 2]),
              "D": sp.atan2(m[1, 2] + m[2, 1], m[1, 1] - m[2, 2])}
    for s, name in ((1, "plus"), (-1, "minus")):
        proper[name] = [sp.atan2(s * m[1, 0], -s * m[2, 0]), sp.atan2(s * sigma, m[0, 0]),
                        sp.atan2(s * m[0, 1], s * m[0, 2])]
    out.append(js_function("euler_proper", tuple(m), proper))
    sigma = sp.sqrt(m[0, 0]**2 + m[0, 1]**2)        # |cos b|, R_x(a) R_y(b) R_z(c)
    tait = {"sigma": sigma, "use_sum": m[0, 2],
            "S": sp.atan2(m[2, 1] + m[1, 0], m[1, 1] - m[2, 0]),
            "D": sp.atan2(m[2, 1] - m[1, 0], m[1, 1] + m[2, 0])}
    for s, name in ((1, "plus"), (-1, "minus")):
        tait[name] = [sp.atan2(-s * m[1, 2], s * m[2, 2]), sp.atan2(m[0, 2], s * sigma),
                      sp.atan2(-s * m[0, 1], s * m[0, 0])]
    out.append(js_function("euler_tait_bryan", tuple(m), tait))
    return out


def axis_angle_quantities() -> str:
    """The quantities of :func:`robotics1.rotations.axis_angle_from_rotation`
    (its Notes): the skew part ``v`` (``2 sin(theta) r``), ``sin`` and ``cos``
    of the angle, the angle, and ``2 (1 - cos theta) r r^T`` from the
    symmetric part (the axis where ``cos(theta) < 0``). The browser picks the
    case with the package's ``SINGULAR_TOL`` and normalizes the column of the
    largest diagonal entry, as the package does."""
    m = sp.Matrix(3, 3, sp.symbols("m0:9", real=True))
    v = sp.Matrix([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]])
    s = sp.sqrt(v.dot(v)) / 2
    c = (m.trace() - 1) / 2
    B = m + m.T - 2 * c * sp.eye(3)  # a positive multiple of r r^T, as in rotations.axis_angle_from_rotation
    return js_function("axis_angle_parts", tuple(m), {"v": list(v), "s": s, "c": c,
                                                      "theta": sp.atan2(s, c), "B": B})


def ex2_functions() -> tuple[list[str], dict]:
    """Exercise 2: wTc(h, r, d, vartheta, varphi) of the rolling cylinder."""
    h, r, d = sp.symbols("h r d", positive=True)
    vt, vp = sp.symbols("vartheta varphi", real=True)
    T = rolling_cylinder.cylinder_pose(h, r, d, vt, vp)
    return [js_function("cylinder_pose", (h, r, d, vt, vp), T)], {}


def ex3_functions() -> tuple[list[str], dict]:
    """Exercise 3: frames of the PPR robot, and the primary workspace boundary."""
    L = sp.Symbol("L", positive=True)
    q = sp.symbols("q1:4", real=True)
    poses = ppr_robot.dh_chain(L).transforms(list(q))
    out = [js_function("ppr_frames", (*q, L), [sp.Matrix(T) for T in poses])]
    text, kinds = ppr_workspace_function("ppr_workspace", ex3.EXAM_Q3)   # the live widget: the exam's q3 range
    out.append(text)
    # The size condition of the construction, found from the package itself:
    # the smallest (range / L) for which the workspace is constructed.
    ratio = {name: _smallest_ratio(name) for name in ("x", "y")}
    return out, {"PPR_PIECE_KINDS": kinds, "PPR_MIN_RATIO": ratio,
                 "PPR_Q3_RANGE": [float(v) for v in ex3.EXAM_Q3]}


def ppr_workspace_function(name: str, q3_range) -> tuple[str, list[str]]:
    """The PPR robot's primary workspace for the exact range ``q3_range`` (which fixes the
    boundary's shape), as the function ``name(q_1m, q_1M, q_2m, q_2M, L)`` of the other limits and
    the link length: its pieces (start, end; an arc's centre and angles) and area; and the
    pieces' kinds."""
    L = sp.Symbol("L", positive=True)
    q1m, q1M, q2m, q2M = sp.symbols("q_1m q_1M q_2m q_2M", real=True)
    W = ppr_robot.workspace(L, (q1m, q1M), (q2m, q2M), q3_range)
    pieces = []
    for p in W.pieces:
        piece = {"start": list(p.start), "end": list(p.end)}
        if p.kind == "arc":
            piece.update(center=list(p.center), start_angle=p.start_angle, end_angle=p.end_angle)
        pieces.append(piece)
    return (js_function(name, (q1m, q1M, q2m, q2M, L), {"pieces": pieces, "area": W.area}),
            [p.kind for p in W.pieces])


def practice_functions() -> tuple[list[str], dict]:
    """Exercise 3 of the practice variants drawn in the browser: the workspace of every q3
    range that :func:`robotics1.exam.ex3.draw` can draw (``[lo, lo + span] pi / step`` from its
    ``DRAW`` table, and the exam's), one generated function each, and ``PPR_PRACTICE``: by the
    range as the data write it (``"q3_min q3_max"``), the function's name and the pieces' kinds."""
    D = ex3.DRAW
    ranges = [(sp.pi * lo / D["q3_step"], sp.pi * (lo + span) / D["q3_step"])
              for lo in range(*D["q3_lo"]) for span in range(*D["q3_span"])] + [tuple(ex3.EXAM_Q3)]
    out, table = [], {}
    for q3_range in ranges:
        key = " ".join(str(v) for v in q3_range)
        if key in table:
            continue
        name = f"ppr_workspace_{len(table)}"
        text, kinds = ppr_workspace_function(name, q3_range)
        out.append(text)
        table[key] = {"function": name, "kinds": kinds}
    return out, {"PPR_PRACTICE": table}


def grading_tables() -> dict:
    """What the Practice page's script needs to build the answer key of a set drawn in the
    browser (``R1PRACTICE.key``, the same key as :func:`robotics1.exam.grading.answer_key`):
    the verdict words, tolerances and slacks of :mod:`robotics1.exam.grading`, each exercise's
    near-miss hints (its ``HINTS``; Exercise 5's wrong-case hints too) and the layout of its
    groups (names, titles, boxes: the exam's key without its values, which no set changes but
    Exercise 4's decimals; Exercise 5's for each target of the exam), and the words of a box's
    decimals and their tolerances (:attr:`robotics1.exam.grading.Box.asked`, ``tol``)."""
    from .exam import ex2, ex4, ex5, grading

    layouts = {}
    for key in ("ex1", "ex2", "ex3", "ex4", "ex5"):
        groups = grading.answer_key(key).to_json()["groups"]
        layouts[key] = [{k: g[k] for k in ("name", "title", "symbol", "boxes")} for g in groups]
    return {"MARKS": grading.MARKS, "SLACK": grading.SLACK, "DEGREE_TOL": grading.DEGREE_TOL,
            "DEGREE_PERIOD": grading.DEGREE_PERIOD, "DEGREE_MIN": grading.DEGREE_MIN,
            "EX4_SIGNIFICANT": ex4.SIGNIFICANT,
            "DEGREE_HINT": grading.DEGREE_HINT, "COUNT_SLACK": ex4.COUNT_SLACK, "EX1_WRONG_R": list(ex1.WRONG_R),
            "HINTS": {"ex1": ex1.HINTS, "ex2": ex2.HINTS, "ex3": ex3.HINTS, "ex4": ex4.HINTS, "ex5": ex5.HINTS},
            "KINDS": list(ex5.KINDS), "KIND_HINTS": ex5.KIND_HINTS, "LAYOUTS": layouts,
            "ASKED": {str(n): grading.Box("x", "x", n).asked for n in range(7)},
            "TOLS": {str(n): grading.Box("x", "x", n).tol for n in range(7)}}


def _smallest_ratio(which: str) -> float:
    """Bisection on the package's own check: the least (high - low) / L that
    ``ppr_robot.workspace`` accepts for the q2 range (``"x"``) or the q1
    range (``"y"``), the other range long."""
    lo, hi = 0.0, 10.0
    for _ in range(60):
        mid = (lo + hi) / 2
        q1_range, q2_range = ((0.0, 100.0), (0.0, mid)) if which == "x" else ((0.0, mid), (0.0, 100.0))
        try:
            ppr_robot.workspace(1.0, q1_range, q2_range, tuple(float(v) for v in ex3.EXAM_Q3))
            hi = mid
        except ValueError:
            lo = mid
    return hi


def ex4_functions() -> tuple[list[str], dict]:
    """Exercise 4: every answer of the gear train as a function of the data.

    ``gear_train.answers`` composes these same package functions; it cannot
    run on symbols as a whole because N is an integer (rounded up, see
    ``transmission.encoder_pulses_per_turn``): the browser rounds the
    generated ``360 / (n_el res)`` with the package's ``rel_tol``, then the
    speed is generated as a function of N. tests/test_jsgen.py compares
    every value with ``gear_train.answers``.
    """
    names = gear_train.GEAR_NAMES
    motor, middle, link = names
    r_m, r_e, r_l, J_m, tau_m, res, rate = sp.symbols(
        "r_m r_e r_l J_m tau_m link_resolution pulse_rate", positive=True)
    train = gear_train.gear_train(r_m, r_e, r_l)
    n = train.reduction(motor, link)
    n_el = train.reduction(middle, link)
    J_l = tr.matched_link_inertia(J_m, n)
    counts = 360 / (n_el * res)
    N = sp.Symbol("N", positive=True)
    speed_e = tr.speed_from_pulse_rate(rate, N)
    dtheta_m = train.angle(motor, given=middle, value=speed_e)
    out = [js_function("gear_train", (r_m, r_e, r_l, J_m, tau_m, res), {
        "n_me": train.reduction(motor, middle), "n_el": n_el, "n": n,
        "J_l": J_l, "ddtheta_l": tr.link_acceleration(tau_m, J_m, J_l, n), "counts": counts}),
        js_function("gear_speed", (r_m, r_e, r_l, rate, N),
                    {"dtheta_m_turns": dtheta_m, "dtheta_m_rad": 2 * sp.pi * dtheta_m}),
        # the roundings: the package's own rules (transmission.PULSES_RULE, DISC_LINES_RULE)
        js_function("encoder_pulses", sorted(tr.PULSES_RULE.free_symbols, key=str), tr.PULSES_RULE),
        js_function("disc_lines", sorted(tr.DISC_LINES_RULE.free_symbols, key=str), tr.DISC_LINES_RULE)]
    consts = {"PULSES_REL_TOL": _default(tr.encoder_pulses_per_turn, "rel_tol"),
              "QUADRATURE": _default(tr.disc_lines, "quadrature"),
              "GEAR_NAMES": list(names),
              "GEAR_SENSES": [train.sense(name, motor) for name in names]}
    return out, consts


def ex5_functions() -> tuple[list[str], dict]:
    """Exercise 5: the RPPR task vector, frames, and the inverse per branch."""
    q = sp.symbols("q1:5", real=True)
    L = sp.Symbol("L", positive=True)
    px, py, pz, alpha = sp.symbols("p_x p_y p_z alpha", real=True)
    chain = rppr.dh_chain(L)
    out = [js_function("rppr_task", (*q, L), rppr.task_vector(list(q), L)),
           js_function("rppr_frames", (*q, L), [sp.Matrix(T) for T in chain.transforms(list(q))])]
    # the quantities that classify (rppr.inverse_kinematics): c = L cos(alpha),
    # rho = |(p_x, p_y)|, margin = rho - |c|, the fixed q2, q4
    c_, q2_, q4_ = rppr.fixed_joints(pz, alpha, L)
    rho = Hypot(px, py)                     # math.hypot(px, py) in the package
    radius = rppr.ws1_radius(alpha, L)      # |c|
    margin = rho - radius
    y1, x1 = rppr.q1_atan2_arguments(px, py, c_, 0)
    target = (px, py, pz, alpha, L)
    out.append(js_function("rppr_classify", target, {
        "c": c_, "rho": rho, "margin": margin, "radius": radius,
        "q2": q2_, "q4": q4_, "q1_single": sp.atan2(y1, x1)}))
    # regular: q3 = +-sqrt(q3^2) with q3^2 = rho^2 - c^2 written, as the package
    # does, as margin * (rho + |c|) (full precision near the cylinder), and q1
    # from the package's atan2 arguments of eq. (6); the bare formula is
    # rppr.branch (checked to agree in tests/test_jsgen.py)
    for sign, name in ((+1, "plus"), (-1, "minus")):
        q3 = sign * sp.sqrt(margin * (rho + radius))
        out.append(js_function(f"rppr_branch_{name}", target,
                               [sp.atan2(*rppr.q1_atan2_arguments(px, py, c_, q3)), q2_, q3, q4_]))
    # the class: the package's decision table (rppr.CLASSIFICATION) printed as one function,
    # the index of the first condition that holds into RPPR_CLASSES
    m, spread, tol = sp.symbols("margin spread tol", real=True)
    classes = [kind for kind, _ in rppr.CLASSIFICATION]
    decide = sp.Piecewise(*((k, cond) for k, (_, cond) in enumerate(rppr.CLASSIFICATION)))
    out.append(js_function("rppr_class_index", (m, spread, tol), decide))
    return out, {"RPPR_TOL": _default(rppr.inverse_kinematics, "tol"), "RPPR_KINDS": list(rppr.KINDS),
                 "RPPR_TEXTS": dict(rppr.RPPRInverse.TEXTS),
                 "RPPR_CLASSES": classes}


# --------------------------------------------------------------------------- #
# what practice variants draw: the tables of the browser's draw.js
# --------------------------------------------------------------------------- #
def _surd(value) -> list[int]:
    """An exact ``(p/q) sqrt(r)`` (``r`` square-free) as ``[p, q, r]``."""
    value = sp.nsimplify(value)
    coeff, rest = value.as_coeff_Mul()
    r = sp.Integer(1) if rest == 1 else rest ** 2
    if not (sp.Rational(coeff) == coeff and r.is_Integer and sp.sqrt(r) == rest or rest == 1):
        raise ValueError(f"Expected a rational times a square root, got {value}.")
    coeff = sp.Rational(coeff)
    return [int(coeff.p), int(coeff.q), int(r)]


def _ratio(value) -> list[int]:
    """An exact decimal (a grid's bound or step, as :class:`robotics1.exam.spec.Grid` reads it) as
    ``[numerator, denominator]``."""
    q = sp.Rational(str(value))
    return [int(q.p), int(q.q)]


def _grid(grid) -> dict:
    return {"lo": _ratio(grid.lo), "step": _ratio(grid.step), "count": grid.count()}


def draw_tables() -> dict:
    """What :func:`robotics1.variants.draw` draws, for the browser's ``draw.js``
    (``R1DRAW.draw(seed)``, the same data for the same seed): the order of the exercises and of
    their edge cases, the edge rate, each datum's grid (exact ``[p, q]`` bounds and steps), each
    exercise's ``DRAW`` table and notes, and the exact values the draws combine (``[p, q, r]``
    for ``(p/q) sqrt(r)``): ``cos(k pi / n)``, ``sin(k pi / n)`` and the radius of the RPPR robot's
    singular cylinder per unit length, ``ws1_radius(k pi / 6, 1)``, for ``k`` in ``[0, 2n)``; and
    the statements' templates (each specification's ``statement``)."""
    from robotics1 import variants
    from robotics1.exam import ex1 as e1, ex2 as e2, ex3 as e3, ex4 as e4, ex5 as e5

    grids = {ex: {d.key: _grid(d.grid) for d in exam.spec_of(ex).data if d.grid is not None}
             for ex in exam.EXERCISES}
    trig = {str(n): {"cos": [_surd(sp.cos(sp.pi * k / n)) for k in range(2 * n)],
                     "sin": [_surd(sp.sin(sp.pi * k / n)) for k in range(2 * n)]} for n in (4, 6)}
    return {
        "exercises": list(exam.EXERCISES), "edge_exercises": list(variants.EDGE_EXERCISES),
        "edge_rate": variants.EDGE_RATE, "grids": grids, "trig": trig,
        "radius6": [_surd(rppr.ws1_radius(sp.pi * k / 6, 1)) for k in range(12)],
        "keys": {ex: list(exam.spec_of(ex).keys) for ex in exam.EXERCISES},
        "ex1": {**e1.DRAW},
        "ex2": {**e2.DRAW, "edge_case": e2.EDGE_CASE},
        "ex3": {**e3.DRAW, "extra": _grid(e3.DRAW["extra"]), "edge_case": e3.EDGE_CASE,
                "exam_q3": [str(v) for v in e3.EXAM_Q3]},
        "ex4": {"resolutions": list(e4.RESOLUTIONS), "resolution_key": "link_resolution_deg"},
        "ex5": {**e5.DRAW, "clearance": _ratio(e5.DRAW["clearance"])},
        # the statements' templates (robotics1.exam.text.fill), by exercise
        "statements": {ex: spec.statement for ex, spec in exam.EXERCISES.items()},
        "target_statement": exam.spec_of("ex5").target_statement,
    }


# --------------------------------------------------------------------------- #
# the controls: each exercise's specification
# --------------------------------------------------------------------------- #
def widget_specs(exercise: str) -> dict:
    """The controls of ``exercise``'s explorer, as the static page's runtime builds them:
    for each, its kind, label, range, step and options, from the exercise's specification
    (:meth:`robotics1.exam.spec.Exercise.live_specs`: the same controls the chapter's
    ipywidgets cell builds), and ``notebook_value``, the start value in JupyterLab (the
    tests check that the live widget starts elsewhere; the runtime ignores it)."""
    spec = exam.spec_of(exercise)
    out = spec.live_specs()
    for name, start in spec.starts().items():
        if isinstance(start, (int, float)) and not isinstance(start, bool):
            out[name]["notebook_value"] = float(start)
    return out


# --------------------------------------------------------------------------- #
# the module
# --------------------------------------------------------------------------- #
GENERATORS = {1: ex1_functions, 2: ex2_functions, 3: ex3_functions, 4: ex4_functions, 5: ex5_functions}


def generate(chapters=tuple(GENERATORS)) -> str:
    """The JavaScript module: ``window.R1GEN`` with the functions, constants and specs."""
    funcs, consts = [], {}
    for n in chapters:
        f, c = GENERATORS[n]()
        funcs += f
        consts.update(c)
    if tuple(chapters) == tuple(GENERATORS):
        consts["DRAW"] = draw_tables()
    specs = {f"ex{n}": widget_specs(f"ex{n}") for n in chapters}
    answers = {f"ex{n}": [[a.name, a.label, a.what] for a in exam.spec_of(f"ex{n}").answers] for n in chapters}
    head = ("// GENERATED by robotics1.jsgen from the robotics1 package's sympy expressions"
            " (sympy.printing.jscode). Do not edit: it is rebuilt on every book build.\n")
    return (head + "(function (root) {\n\"use strict\";\nconst R1GEN = {\n"
            + ",\n".join(funcs) + "\n};\n"
            + f"R1GEN.consts = {json.dumps(consts)};\n"
            + f"R1GEN.specs = {json.dumps(specs)};\n"
            + f"R1GEN.answers = {json.dumps(answers)};\n"
            + "root.R1GEN = R1GEN;\n"
            + "if (typeof module !== 'undefined') { module.exports = R1GEN; }\n"
            + "})(typeof window !== 'undefined' ? window : globalThis);\n")


def generate_practice() -> str:
    """The JavaScript module of the Practice page that draws new sets (``book/practice/new``):
    ``window.R1GEN_PRACTICE`` with :func:`practice_functions` (kept apart from :func:`generate`'s
    module, which every chapter with a live widget loads)."""
    funcs, consts = practice_functions()
    consts["GRADING"] = grading_tables()
    head = ("// GENERATED by robotics1.jsgen (generate_practice) from the robotics1 package's sympy expressions."
            " Do not edit: it is rebuilt on every book build.\n")
    return (head + "(function (root) {\n\"use strict\";\nconst R1GEN_PRACTICE = {\n"
            + ",\n".join(funcs) + "\n};\n"
            + f"R1GEN_PRACTICE.consts = {json.dumps(consts)};\n"
            + "root.R1GEN_PRACTICE = R1GEN_PRACTICE;\n"
            + "if (typeof module !== 'undefined') { module.exports = R1GEN_PRACTICE; }\n"
            + "})(typeof window !== 'undefined' ? window : globalThis);\n")


def inputs_digest(chapters=tuple(GENERATORS)) -> str:
    """A digest of everything :func:`generate` reads: the package's sources (this module, the
    models, the exercises' specifications and the data file) and the sympy that prints the code."""
    h = hashlib.sha256(f"sympy {sp.__version__} chapters {tuple(chapters)}".encode())
    package = pathlib.Path(__file__).resolve().parent
    for f in sorted([*package.rglob("*.py"), *package.rglob("*.toml")]):
        h.update(f"\0{f.relative_to(package)}\0".encode())
        h.update(f.read_bytes())
    return h.hexdigest()[:20]


def generate_cached(chapters=tuple(GENERATORS), cache: pathlib.Path = CACHE, practice: bool = False) -> str:
    """:func:`generate` (or, with ``practice``, :func:`generate_practice`), kept on disk under
    :func:`inputs_digest`: the book build and the tests (which ``./run test`` runs at the same
    time) generate it once between them, and again only when something it reads has changed.
    A lock makes a second process wait for the first one's result rather than generate it too."""
    cache.mkdir(parents=True, exist_ok=True)
    stem = "practice" if practice else "widgets"
    path = cache / f"{stem}-{inputs_digest(chapters)}.js"
    with open(cache / "lock", "a") as lock:
        if fcntl is not None:
            fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            if path.exists():
                return path.read_text(encoding="utf-8")
            text = generate_practice() if practice else generate(chapters)
            for old in [*cache.glob(f"{stem}-*.js"), *cache.glob("robotics1-*.js")]:   # one of each kept:
                old.unlink()                                                         # the current one
            tmp = path.with_suffix(".tmp")
            tmp.write_text(text, encoding="utf-8")
            tmp.replace(path)
            return text
        finally:
            with contextlib.suppress(OSError):
                if fcntl is not None:
                    fcntl.flock(lock, fcntl.LOCK_UN)


def main(argv: list[str]) -> int:
    text = generate()
    if argv and argv[0] != "--check":
        out = pathlib.Path(argv[0])
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(text, encoding="utf-8")
        print(f"wrote {out} ({len(text)} bytes)")
    else:
        print(f"{text.count(': function (')} functions, {len(text)} bytes")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
