r"""The exam's five exercises as functions of their data: solve any data.

Each exercise of the midterm of 22 November 2024 is a function of named data
(the keys of ``./run solve``, listed in :data:`KEYS`) that returns every
answer, computed by the package's models and topic modules (no formula is
written here), as plain numbers, lists and strings (JSON-ready):

* ``ex1``: ``alpha beta gamma axis theta`` -> ``R_i R_f R_if kind sigma solutions``;
* ``ex2``: ``h r d vartheta varphi`` -> ``wTc``;
* ``ex3``: ``L``, ``q1_min q1_max``, ``q2_min q2_max``, ``q3_min q3_max`` ->
  ``vertices area pieces``;
* ``ex4``: ``r_m r_e r_l J_m tau_m``, ``link_resolution_deg``, ``pulse_rate`` ->
  ``n_me n_el n J_l ddtheta_l N N_e``, ``dtheta_m_turns dtheta_m_rad``;
* ``ex5``: ``L p_x p_y p_z alpha`` -> ``kind solutions fixed``.

Values are numbers or expressions, parsed exactly and safely by
:func:`parse_value` (no ``eval``): ``"pi/6"``, ``"-3*pi/4"``, ``"7.1e-4"``
(the rational 71/100000), ``"sqrt(2)/2"``; ``axis`` is three of them
separated by commas. Data that break an exercise's assumptions raise
:class:`DataError`, whose one-line message names the datum.

The exam's own data are in the package's ``exam/data/midterm-2024-11-22.toml``
(:func:`load_data`); the chapters and ``./run solve`` read them from there.

Examples
--------
>>> ans = solve("ex4", {"r_m": "0.5", "r_e": "40", "r_l": "10", "J_m": "7.1e-4",
...                     "tau_m": "10", "link_resolution_deg": "0.01", "pulse_rate": "100"})
>>> ans["N"], ans["N_e"], round(ans["J_l"], 3)
(144000, 36000, 0.284)
>>> solve("ex5", {"L": "1.5", "p_x": "0", "p_y": "1.5", "p_z": "4", "alpha": "0"})["kind"]
'singular-single'
>>> solve("ex2", {"h": "0.5", "r": "-0.1", "d": "1.5", "vartheta": "0", "varphi": "0"})
Traceback (most recent call last):
...
robotics1.exam.DataError: r: expected the cylinder's radius to be > 0, got -0.1.
"""

from __future__ import annotations

import ast
import math
import pathlib
import re
import sys

if sys.version_info >= (3, 11):
    import tomllib
else:   # Python 3.10: the same parser, from PyPI (a dependency there)
    import tomli as tomllib

import numpy as np
import sympy as sp

# --- the package's models and topic modules: every formula comes from here ---
from ..models import gear_train as _gears
from ..models import ppr_robot as _ppr
from ..models import rppr_robot as _rppr
from ..models.rolling_cylinder import cylinder_pose as _cylinder_pose
from ..rotations import euler_from_rotation, rotation_from_axis_angle, rotation_from_euler

__all__ = ["KEYS", "ANSWERS", "DataError", "parse_value", "parse_data", "load_data", "exam_data", "exam_values",
           "exam_targets",
           "solve", "ex1", "ex2", "ex3", "ex4", "ex5", "format_text"]

#: The data keys of each exercise, in the order of the exam's text.
KEYS = {
    "ex1": ("alpha", "beta", "gamma", "axis", "theta"),
    "ex2": ("h", "r", "d", "vartheta", "varphi"),
    "ex3": ("L", "q1_min", "q1_max", "q2_min", "q2_max", "q3_min", "q3_max"),
    "ex4": ("r_m", "r_e", "r_l", "J_m", "tau_m", "link_resolution_deg", "pulse_rate"),
    "ex5": ("L", "p_x", "p_y", "p_z", "alpha"),
}

#: The answers of each exercise, in the order they are printed.
ANSWERS = {
    "ex1": ("R_i", "R_f", "R_if", "kind", "sigma", "solutions"),
    "ex2": ("wTc",),
    "ex3": ("vertices", "area", "pieces"),
    "ex4": ("n_me", "n_el", "n", "J_l", "ddtheta_l", "N", "N_e", "dtheta_m_turns", "dtheta_m_rad"),
    "ex5": ("kind", "solutions", "fixed"),
}

#: The exam's data file, shipped inside the package (``robotics1/exam/data/``).
DATA_FILE = pathlib.Path(__file__).resolve().parent / "data" / "midterm-2024-11-22.toml"


class DataError(ValueError):
    """Data that break an exercise's assumptions; the message names the datum."""


# ------------------------------------------------------------------ parsing
_CONSTANTS = {"pi": sp.pi, "e": sp.E}
_FUNCTIONS = {"sqrt": sp.sqrt, "sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "asin": sp.asin,
              "acos": sp.acos, "atan": sp.atan, "atan2": sp.atan2, "exp": sp.exp, "log": sp.log,
              "abs": sp.Abs}
_BINARY = {ast.Add: lambda a, b: a + b, ast.Sub: lambda a, b: a - b, ast.Mult: lambda a, b: a * b,
           ast.Div: lambda a, b: a / b, ast.Pow: lambda a, b: a ** b}
_MAX_LENGTH = 200   # characters of one value: an expression, not a program


def parse_value(text, name: str = "value"):
    """An exact sympy number from a number or an arithmetic expression.

    The text is parsed with Python's ``ast`` module and only numbers, ``+ - * / **``,
    parentheses, the constants ``pi`` and ``e`` and the functions ``sqrt sin
    cos tan asin acos atan atan2 exp log abs`` are accepted (nothing is
    evaluated by Python). A decimal literal is exact: ``"7.1e-4"`` is
    ``Rational(71, 100000)``.

    Parameters
    ----------
    text : str or number
    name : str
        The datum's name, for the error message.

    Returns
    -------
    sympy.Expr
        A real number without free symbols.

    Raises
    ------
    DataError
        Anything else (names, attributes, complex or infinite values), naming the datum.

    Examples
    --------
    >>> parse_value("7.1e-4"), parse_value("-3*pi/4"), parse_value("sqrt(2)/2")
    (71/100000, -3*pi/4, sqrt(2)/2)
    >>> parse_value("__import__('os')", "alpha")
    Traceback (most recent call last):
    ...
    robotics1.exam.DataError: alpha: expected a number or an expression of numbers, pi, sqrt, sin, ..., got "__import__('os')" (unknown function __import__).
    """
    if isinstance(text, bool):
        raise DataError(f"{name}: expected a number, got {text!r}.")
    if isinstance(text, (int, np.integer)):
        text = str(int(text))
    elif isinstance(text, (float, np.floating)):
        text = repr(float(text))
    if not isinstance(text, str):
        raise DataError(f"{name}: expected a number or an expression, got {text!r}.")
    source = text.strip()

    def bad(why):
        return DataError(f"{name}: expected a number or an expression of numbers, pi, sqrt, sin, ..., "
                         f"got {text!r} ({why}).")

    if not source:
        raise DataError(f"{name}: expected a number, got an empty value.")
    if len(source) > _MAX_LENGTH:
        raise bad(f"longer than {_MAX_LENGTH} characters")
    try:
        tree = ast.parse(source, mode="eval")
    except SyntaxError:
        raise bad("not an expression") from None

    def build(node):
        if isinstance(node, ast.Constant):
            if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
                raise bad(f"{node.value!r} is not a number")
            literal = ast.get_source_segment(source, node) or repr(node.value)
            return sp.Rational(literal.replace("_", "")) if isinstance(node.value, float) else sp.Integer(node.value)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            value = build(node.operand)
            return -value if isinstance(node.op, ast.USub) else value
        if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
            left, right = build(node.left), build(node.right)
            if isinstance(node.op, ast.Pow) and abs(float(right)) > 64:
                raise bad("an exponent beyond 64")
            return _BINARY[type(node.op)](left, right)
        if isinstance(node, ast.Name):
            if node.id in _CONSTANTS:
                return _CONSTANTS[node.id]
            raise bad(f"unknown name {node.id}")
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and not node.keywords:
            if node.func.id not in _FUNCTIONS:
                raise bad(f"unknown function {node.func.id}")
            return _FUNCTIONS[node.func.id](*(build(a) for a in node.args))
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
            raise bad(f"unknown function {node.func.id}")
        raise bad(f"{type(node).__name__.lower()} is not allowed")

    try:
        value = build(tree.body)
    except (TypeError, ZeroDivisionError) as err:
        raise bad(str(err)) from None
    if value.has(sp.zoo, sp.oo, -sp.oo, sp.nan) or value.free_symbols:
        raise bad("not a finite number")
    number = complex(value.evalf(30))
    if not math.isfinite(number.real) or abs(number.imag) > 1e-30 * max(1.0, abs(number.real)):
        raise bad("not a finite real number")
    return value


def _vector(text, name: str, n: int):
    if isinstance(text, (list, tuple)):
        parts = list(text)
    elif isinstance(text, str):
        parts = [p for p in text.split(",")]
    else:
        raise DataError(f"{name}: expected {n} comma-separated numbers, got {text!r}.")
    if len(parts) != n:
        raise DataError(f"{name}: expected {n} comma-separated numbers, got {len(parts)}: {text!r}.")
    return tuple(parse_value(p, f"{name}[{k}]") for k, p in enumerate(parts))


def parse_data(exercise: str, data: dict) -> dict:
    """The exercise's data, each parsed exactly (``axis``: a 3-tuple).

    Raises
    ------
    DataError
        For an unknown exercise, a missing or unknown key, or a value that is
        not a number or an expression of numbers.
    """
    keys = _keys(exercise)
    unknown = [k for k in data if k not in keys]
    if unknown:
        name = unknown[0] if str(unknown[0]).isidentifier() else repr(unknown[0])   # one line, even for "a\nb"
        raise DataError(f"{name}: unknown key for {exercise} (its keys: {' '.join(keys)}).")
    missing = [k for k in keys if k not in data]
    if missing:
        raise DataError(f"{missing[0]}: missing for {exercise} (give {' '.join(f'{k}=...' for k in missing)}).")
    return {k: (_vector(data[k], k, 3) if k == "axis" else parse_value(data[k], k)) for k in keys}


def _keys(exercise: str) -> tuple:
    if exercise not in KEYS:
        raise DataError(f"exercise: expected one of {', '.join(KEYS)}, got {exercise!r}.")
    return KEYS[exercise]


def load_data(path=None) -> dict:
    """The exam's data file (TOML): a table per exercise, values as strings.

    ``path`` defaults to the exam's own file, which ships inside the package
    (:data:`DATA_FILE`), so an installed wheel finds it too.
    Returns the raw tables; :func:`exam_data` gives one exercise parsed.
    """
    path = pathlib.Path(path) if path is not None else DATA_FILE
    with open(path, "rb") as f:
        return tomllib.load(f)


def exam_data(exercise: str, target: str | None = None, path=None) -> dict:
    """The exam's data of one exercise as ``solve`` takes them (strings).

    Exercise 5 has four targets (``r_d1`` ... ``r_d4``); ``target`` picks one
    and spreads it into ``p_x p_y p_z alpha``.

    Examples
    --------
    >>> exam_data("ex5", "r_d4")
    {'L': '1.5', 'p_x': '0', 'p_y': '1.5', 'p_z': '4', 'alpha': '0'}
    """
    table = dict(load_data(path)[exercise])
    if exercise == "ex5":
        targets = table.pop("targets")
        if target is None:
            raise DataError(f"target: Exercise 5 has the targets {', '.join(targets)}; name one.")
        parts = [p.strip() for p in targets[target].split(",")]
        table.update(zip(("p_x", "p_y", "p_z", "alpha"), parts))
    return table


def exam_values(exercise: str, target: str | None = None, path=None) -> dict:
    """The exam's data of one exercise, parsed exactly (what the chapters use).

    Examples
    --------
    >>> exam_values("ex1")["theta"], exam_values("ex4")["J_m"]
    (pi/6, 71/100000)
    >>> exam_values("ex5", "r_d1")["alpha"]
    -pi/4
    """
    return parse_data(exercise, exam_data(exercise, target, path))


def exam_targets(path=None) -> dict:
    """Exercise 5's four task targets, ``r_d1`` ... ``r_d4`` -> ``(p_x, p_y, p_z, alpha)``, exact.

    Examples
    --------
    >>> exam_targets()["r_d2"]
    (0, 0, 3, pi/2)
    """
    targets = load_data(path)["ex5"]["targets"]
    return {name: _vector(text, name, 4) for name, text in targets.items()}


# ------------------------------------------------------------------ checks
def _positive(data, name, what):
    if not data[name] > 0:
        raise DataError(f"{name}: expected {what} to be > 0, got {_show(data[name])}.")


def _show(value) -> str:
    value = sp.sympify(value)
    if value.is_Rational or value.is_Float:
        return f"{float(value):.12g}"
    return f"{value} = {float(value):.6g}"


def _f(value) -> float:
    return float(value) + 0.0


def _finite(value, answer: str, keys: tuple, data: dict):
    """An exactly computed answer as a float (an int stays an int), or the
    DataError naming the first of the ``keys`` it comes from when the float
    overflows: the answer is not representable."""
    try:
        number = float(value)
    except OverflowError:   # an int beyond the float range
        number = math.inf
    if not math.isfinite(number):
        given = ", ".join(f"{k} = {_show(data[k])}" for k in keys)
        raise DataError(f"{keys[0]}: expected data whose {answer} is a finite float, "
                        f"got {answer} = {sp.N(value, 6)} from {given}.")
    return int(value) if isinstance(value, (int, sp.Integer)) else number + 0.0


#: The package's names of each exercise's data (parameters, vector entries,
#: ranges) -> the user's keys, so that a check of the package that refuses a
#: datum names the key the user typed (ex5's ``r_d[2]`` is ``p_z``).
_PACKAGE_NAMES = {
    "ex1": {"angles[0]": "alpha", "angles[1]": "beta", "angles[2]": "gamma", "angles": "alpha, beta, gamma",
            "r": "axis", "R": "axis"},
    "ex2": {"rolled angle": "rolled angle", "angle": "d/r"},
    "ex3": {"radius": "L", "x_range low": "q2_min", "x_range high": "q2_max", "x_range": "q2_min, q2_max",
            "y_range low": "q1_min", "y_range high": "q1_max", "y_range": "q1_min, q1_max",
            "x_m": "q2_min", "x_M": "q2_max", "y_m": "q1_min", "y_M": "q1_max",
            "phi_m": "q3_min + pi/2", "phi_M": "q3_max + pi/2", "x range": "q2 range (q2_min, q2_max)",
            "y range": "q1 range (q1_min, q1_max)", "q1_range": "q1_min, q1_max", "q2_range": "q2_min, q2_max",
            "q3_range": "q3_min, q3_max"},
    "ex4": {"radius 0": "r_m", "radius 1": "r_e", "radius 2": "r_l", "link_resolution": "link_resolution_deg",
            "encoder_per_link": "n_el"},
    "ex5": {"r_d[0]": "p_x", "r_d[1]": "p_y", "r_d[2]": "p_z", "r_d[3]": "alpha", "r_d": "(p_x, p_y, p_z, alpha)"},
}


def _as_data_error(exercise: str, err: ValueError) -> DataError:
    """A ``ValueError`` of the package's checks as a DataError in the user's
    words: its internal names replaced by the keys, the first key named in front."""
    names = _PACKAGE_NAMES[exercise]
    pattern = re.compile(r"(?<![\w\[])(" + "|".join(map(re.escape, sorted(names, key=len, reverse=True)))
                         + r")(?![\w\[])")
    text = pattern.sub(lambda m: names[m.group(1)], str(err))
    named = re.search(r"(?<![\w\[])(" + "|".join(map(re.escape, KEYS[exercise])) + r")(?![\w\[])", text)
    key = named.group(1) if named else exercise
    return DataError(f"{key}: {text[:1].lower()}{text[1:]}")


def _matrix(M) -> list:
    return (np.asarray(M, dtype=float) + 0.0).tolist()


# ------------------------------------------------------------------ the exercises
def ex1(alpha, beta, gamma, axis, theta) -> dict:
    """Exercise 1: ``R_i`` from ZXY Euler angles (moving axes), ``R_f`` from
    axis-angle (the axis normalised), ``R_if = R_i^T R_f`` and its YXY RPY
    angles (fixed axes) with their case.

    For a singular ``R_if`` (``sigma = |sin chi| = 0``) ``solutions`` is empty
    and ``fixed`` gives the middle angle and the fixed combination of the
    outer two."""
    if all(c == 0 for c in axis):
        raise DataError(f"axis: expected a nonzero vector, got ({', '.join(map(str, axis))}).")
    r = np.array([float(c) for c in axis])
    # scaled by a power of 2 first (exact): the norm of a huge axis (1e300) would
    # overflow and that of a tiny one (1e-300) underflow to 0
    r = np.ldexp(r, -math.frexp(float(np.max(np.abs(r))))[1])
    r = r / np.linalg.norm(r)
    R_i = rotation_from_euler("ZXY", tuple(float(v) for v in (alpha, beta, gamma)), axes="moving")
    R_f = rotation_from_axis_angle(r, float(theta))
    R_if = R_i.T @ R_f
    sol = euler_from_rotation(R_if, "YXY", axes="fixed")
    out = {"R_i": _matrix(R_i), "R_f": _matrix(R_f), "R_if": _matrix(R_if), "kind": sol.kind,
           "sigma": _f(sol.measure), "solutions": [[_f(a) for a in s] for s in sol.solutions],
           "axis_unit": [_f(c) for c in r]}
    if sol.kind == "singular":
        combination = "phi + psi" if sol.combination == "sum" else "phi - psi"
        out["fixed"] = {"chi": _f(sol.middle), combination: _f(sol.value)}
    return out


def ex2(h, r, d, vartheta, varphi) -> dict:
    """Exercise 2: the final pose ``wTc`` of the cylinder that rolls by ``d``
    along ``y_w``, turns by ``vartheta`` about ``z_w``, then by ``varphi``
    about its current ``z_c``."""
    data = dict(h=h, r=r, d=d)
    _positive(data, "h", "the cylinder's height")
    _positive(data, "r", "the cylinder's radius")
    if not d >= 0:
        raise DataError(f"d: expected the rolled distance to be >= 0 (the exam's d > 0), got {_show(d)}.")
    T = _cylinder_pose(*(float(v) for v in (h, r, d, vartheta, varphi)))
    return {"wTc": _matrix(T)}


def ex3(L, q1_min, q1_max, q2_min, q2_max, q3_min, q3_max) -> dict:
    """Exercise 3: the primary workspace of the PPR robot, ``p = (q2 - L sin q3,
    q1 + L cos q3)`` in the world frame of Fig. 2: its boundary's corner
    points counter-clockwise, its area and the kinds of its pieces."""
    _positive(dict(L=L), "L", "the last link's length")
    for i in (1, 2):
        lo, hi = (q1_min, q1_max) if i == 1 else (q2_min, q2_max)
        if not hi - lo > 2 * L:
            raise DataError(f"q{i}_max: expected q{i}_max - q{i}_min > 2L (the exam's assumption), "
                            f"got q{i}_max - q{i}_min = {_show(hi - lo)} <= 2L = {_show(2 * L)}.")
    if not q3_max >= q3_min:
        raise DataError(f"q3_max: expected q3_max >= q3_min, got {_show(q3_max)} < {_show(q3_min)}.")
    if not q3_max - q3_min <= 2 * sp.pi:
        raise DataError(f"q3_max: expected q3_max - q3_min <= 2*pi, got {_show(q3_max - q3_min)}.")
    W = _ppr.workspace(float(L), (float(q1_min), float(q1_max)), (float(q2_min), float(q2_max)),
                       (float(q3_min), float(q3_max)))
    return {"vertices": [[_f(x), _f(y)] for x, y in W.vertices], "area": _f(W.area),
            "pieces": [p.kind for p in W.pieces], "_boundary": W}


def ex4(r_m, r_e, r_l, J_m, tau_m, link_resolution_deg, pulse_rate) -> dict:
    """Exercise 4: reductions, the matched link inertia, the link acceleration,
    the encoder's counts per turn (with x4 quadrature) and disc lines, and the
    motor speed for a count rate. Computed exactly, printed as numbers."""
    data = dict(r_m=r_m, r_e=r_e, r_l=r_l, J_m=J_m, tau_m=tau_m, link_resolution_deg=link_resolution_deg)
    for name, what in (("r_m", "the motor gear's radius"), ("r_e", "the middle gear's radius"),
                       ("r_l", "the link gear's radius"), ("J_m", "the motor inertia"),
                       ("link_resolution_deg", "the link resolution")):
        _positive(data, name, what)
    if not pulse_rate >= 0:
        raise DataError(f"pulse_rate: expected a count rate >= 0, got {_show(pulse_rate)}.")
    a = _gears.answers(r_m, r_e, r_l, J_m, tau_m, link_resolution_deg, pulse_rate)   # exact data: exact
    data["pulse_rate"] = pulse_rate
    gears, speed = ("r_l", "r_m"), ("pulse_rate", "link_resolution_deg", "r_m", "r_e")
    return {name: _finite(a[label], name, keys, data) for name, label, keys in (
        ("n_me", "n_me", ("r_e", "r_m")), ("n_el", "n_el", ("r_l", "r_e")), ("n", "n", gears),
        ("J_l", "J_l [kg m^2]", ("J_m", *gears)), ("ddtheta_l", "ddtheta_l [rad/s^2]", ("tau_m", "J_m", *gears)),
        ("N", "N [pulses/turn]", ("link_resolution_deg", "r_l", "r_e")),
        ("N_e", "N_e [disc lines]", ("link_resolution_deg", "r_l", "r_e")),
        ("dtheta_m_turns", "dtheta_m [turns/s]", speed), ("dtheta_m_rad", "dtheta_m [rad/s]", speed))}


def ex5(L, p_x, p_y, p_z, alpha) -> dict:
    """Exercise 5: the classified closed-form inverse kinematics of the RPPR
    robot for the task target ``(p_x, p_y, p_z, alpha)``."""
    _positive(dict(L=L), "L", "the last link's length")
    res = _rppr.inverse_kinematics([float(v) for v in (p_x, p_y, p_z, alpha)], float(L))
    fixed = {k: _f(v) for k, v in dict(res.fixed).items()} if res.kind == "singular-infinite" else {}
    return {"kind": res.kind, "solutions": [[_f(v) for v in q] for q in res.solutions], "fixed": fixed,
            "margin": _f(res.measure), "reason": res.reason}


_SOLVERS = {"ex1": ex1, "ex2": ex2, "ex3": ex3, "ex4": ex4, "ex5": ex5}


def solve(exercise: str, data: dict, objects: bool = False) -> dict:
    """Every answer of ``exercise`` for ``data`` (key -> string or number).

    The answers are those of :data:`ANSWERS` (plus a few extras: Exercise 1's
    normalised ``axis_unit`` and, when singular, ``fixed``; Exercise 5's
    ``margin`` and ``reason``), as floats, ints, strings and lists. With
    ``objects=True`` the package's own result objects are kept too, under
    keys starting with ``_`` (e.g. Exercise 3's ``_boundary``).

    Raises
    ------
    DataError
        Naming the datum that is missing, unknown or breaks the exercise's assumptions.
    """
    values = parse_data(exercise, data)
    try:
        out = _SOLVERS[exercise](**values)
    except DataError:
        raise
    except ValueError as err:   # a check of the package: named in the user's keys
        raise _as_data_error(exercise, err) from None
    return out if objects else {k: v for k, v in out.items() if not k.startswith("_")}


# ------------------------------------------------------------------ text
def _fmt(x, decimals):
    return f"{x + 0.0:.{decimals}f}"


def _rows(M, decimals, indent="  "):
    width = max(len(_fmt(v, decimals)) for row in M for v in row)
    return "\n".join(indent + "[" + "  ".join(_fmt(v, decimals).rjust(width) for v in row) + "]" for row in M)


def format_text(exercise: str, answers: dict, decimals: int = 4) -> str:
    """The answers as readable text, at ``decimals`` decimals."""
    lines = []
    for key in ANSWERS[exercise] + tuple(k for k in ("fixed", "margin", "reason") if k in answers
                                         and k not in ANSWERS[exercise]):
        value = answers[key]
        if key in ("R_i", "R_f", "R_if", "wTc"):
            lines.append(f"{key} =\n{_rows(value, decimals)}")
        elif key == "solutions":
            names = "(phi, chi, psi) [rad]" if exercise == "ex1" else "q = (q1, q2, q3, q4) [rad, m, m, rad]"
            body = "\n".join("  (" + ", ".join(_fmt(v, decimals) for v in s) + ")" for s in value)
            if not body:
                body = {"singular": "  infinitely many: only the fixed values below are determined",
                        "singular-infinite": "  infinitely many: q1 is free, the fixed values below"}.get(
                    answers.get("kind"), "  none")
            lines.append(f"solutions {names}:\n{body}")
        elif key == "vertices":
            body = "\n".join(f"  P{k} = ({_fmt(x, decimals)}, {_fmt(y, decimals)})"
                             for k, (x, y) in enumerate(value, start=1))
            lines.append(f"vertices (x_w, y_w), counter-clockwise:\n{body}")
        elif key == "pieces":
            lines.append("pieces = " + ", ".join(f"P{k}-P{k % len(value) + 1} {p}" for k, p in enumerate(value, 1)))
        elif key == "fixed":
            lines.append("fixed: " + (", ".join(f"{k} = {_fmt(v, decimals)}" for k, v in value.items()) or "-"))
        elif isinstance(value, int):
            lines.append(f"{key} = {value}")
        elif isinstance(value, float):
            lines.append(f"{key} = {value:.{decimals}g}" if abs(value) >= 10 ** 5 or 0 < abs(value) < 10 ** -decimals
                         else f"{key} = {_fmt(value, decimals)}")
        else:
            lines.append(f"{key} = {value}")
    return "\n".join(lines)
