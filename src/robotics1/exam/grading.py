r"""Answer checks: every correct answer accepted, near misses told what went wrong.

An exercise's answers are checked in **groups** of boxes (a whole matrix, the
two triples of a YXY inverse problem, one target's joint values). A group is
right when the typed values meet one of its **right** alternatives; each
alternative is a list of :class:`Condition`\ s, and a condition is one box's
value, a word (``free``, ``none``, a case picked from a list), or a linear
combination of boxes (``phi + psi`` of a singular case), angles modulo
``2 pi``. A wrong group is compared with its **near misses**, the answers of
likely mistakes (a transposed matrix, a sign flipped, degrees instead of
radians, values of two different solutions), each with a hint naming the step
that most likely went wrong.

The tolerance of a box is half a unit of the last decimal asked (``tol``,
stored in the key); a combination's is the sum of its boxes' (times the
coefficients); a near miss may name a looser one. A tiny relative slack
(:data:`SLACK`) absorbs the binary rounding of a value lying exactly half-way.

Every specification (:mod:`robotics1.exam.ex1` ... ``ex5``) writes its groups
from its answers (``Exercise.grading``); :func:`answer_key` builds the key of any
data. The same key, as JSON (:meth:`AnswerKey.to_json`), is what the Practice
pages' script (``_static/check-answer.js``) reads and interprets with the same
rules; the tests check that both give the same verdicts.

Examples
--------
>>> key = answer_key("ex4")
>>> key.grade({"J_l": "0.284"}, groups=("J_l",)).right
True
>>> report = key.grade({"J_l": "0.0142"}, groups=("J_l",))
>>> report.boxes["J_l"], report.hints
('wrong', ['$J_l$ is $J_m n^2$, not $J_m n$: the inertia seen through a reduction $n$ grows with its square.'])
"""

from __future__ import annotations

import dataclasses
import json
import math
import re

__all__ = ["SLACK", "DEGREE_TOL", "DEGREE_PERIOD", "DEGREE_MIN", "DEGREE_HINT", "MARKS", "Box", "Condition", "Alternative", "Group", "AnswerKey", "Report",
           "answer_key", "key_of", "parse_typed", "value_box", "word", "equal", "combination", "matrix_boxes",
           "matrix_conditions", "matrix_group", "degree_misses", "grade_group"]

#: Relative slack on every tolerance: binary rounding only, never a digit.
SLACK = 1e-9
#: A verdict in words (as the Practice pages' script writes it, and the student notebooks).
MARKS = {"right": "✔ right", "wrong": "✘ not this one", "incomplete": "… incomplete", "empty": "(empty)"}
#: The tolerance, in degrees, of a "degrees instead of radians" near miss (a value typed to a tenth of a degree).
DEGREE_TOL = 0.05
#: A "degrees" near miss holds modulo a turn, as its angle does in radians (-180 and 180 alike)
DEGREE_PERIOD = 360.0
#: An angle at most this small (rad) reads nearly alike in degrees: it gets no "degrees" near miss
DEGREE_MIN = 0.01
#: The hint of a "degrees instead of radians" near miss (:func:`degree_misses`).
DEGREE_HINT = r"Degrees? The angles are asked in radians (multiply degrees by $\pi/180$)."

_NUMBER = re.compile(r"^[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?$")
_SPACE = re.compile(r"^[ \t\n\r\f\v\u00a0]+|[ \t\n\r\f\v\u00a0]+$")   # the same in check-answer.js


def parse_typed(text):
    """A typed value: ``None`` (empty), a float (``1,5`` and the Unicode minus accepted) or a
    lower-case word. What a notebook cell holds is taken too: ``...`` (the student notebooks'
    "not answered yet") is empty, a number of any kind (sympy's, numpy's) its float.

    >>> parse_typed(" \N{MINUS SIGN}1,5 "), parse_typed("Free"), parse_typed(""), parse_typed(...)
    (-1.5, 'free', None, None)
    """
    if text is None or text is ...:
        return None
    if isinstance(text, (int, float)) and not isinstance(text, bool):
        return float(text)
    if not isinstance(text, (str, bool)):
        try:                       # a sympy or numpy number (a bool is a word, not a number)
            return float(text)
        except (TypeError, ValueError):
            text = str(text)
    t = _SPACE.sub("", str(text)).replace("\u2212", "-").replace(",", ".")
    if t == "":
        return None
    if _NUMBER.match(t):
        return float(t)
    return t.lower()


@dataclasses.dataclass(frozen=True)
class Box:
    """One box a reader fills in: its key, its label (Markdown with inline math), how many
    decimals it asks (``None``: a word or a case), the cases to pick from (a drop-down) and,
    for an entry of a matrix, its ``(row, column)``."""

    key: str
    label: str
    decimals: int | None = 4
    choices: tuple[str, ...] = ()
    cell: tuple[int, int] | None = None

    @property
    def tol(self) -> float:
        """Half a unit of the last decimal asked (0 for a word)."""
        return 0.0 if self.decimals is None else 0.5 * 10.0 ** -self.decimals

    @property
    def asked(self) -> str:
        """What the box asks for, in words: ``4 decimals``, ``a whole number`` ("" for a word or a case)."""
        return _asked(self.decimals)


def _asked(decimals) -> str:
    if decimals is None:
        return ""
    return "a whole number" if decimals == 0 else f"{decimals} decimal{'s' if decimals != 1 else ''}"


@dataclasses.dataclass(frozen=True)
class Condition:
    """``sum(coef * box) == value`` within the tolerance (modulo ``2 pi`` if ``angle``, modulo
    ``period`` if one is given: 360 for an angle in degrees), or, when
    ``value`` is a string, the one box's word equals it."""

    terms: tuple[tuple[str, float], ...]
    value: float | str
    angle: bool = False
    tol: float | None = None     #: None: the boxes' tolerances, times the coefficients
    period: float | None = None  #: the value holds modulo this too (360: degrees); ``angle`` is 2 pi

    @property
    def keys(self) -> tuple[str, ...]:
        return tuple(k for k, _ in self.terms)


@dataclasses.dataclass(frozen=True)
class Alternative:
    """A set of conditions that hold together: a right answer, or a near miss and its hint."""

    conditions: tuple[Condition, ...]
    hint: str = ""


@dataclasses.dataclass(frozen=True)
class Group:
    """Boxes checked together, their right alternatives and their near misses."""

    name: str
    title: str
    boxes: tuple[Box, ...]
    right: tuple[Alternative, ...]
    misses: tuple[Alternative, ...] = ()
    symbol: str = ""     #: a matrix's LaTeX, when the boxes are its entries (``PREFIX_ij``)


# ------------------------------------------------------------------ building keys
def value_box(key, value, angle=False) -> Condition:
    """The box ``key`` holds ``value`` (a number)."""
    return Condition(((key, 1.0),), float(value), angle)


def equal(keys, values, angle=False, tol=None) -> tuple[Condition, ...]:
    """Each box of ``keys`` holds the value of ``values`` at the same place."""
    return tuple(Condition(((k, 1.0),), float(v), angle, tol) for k, v in zip(keys, values))


def word(key, text) -> Condition:
    """The box ``key`` holds the word (or the case) ``text``."""
    return Condition(((key, 1.0),), str(text).lower())


def combination(coefs: dict, value, angle=False) -> Condition:
    """``sum(coef * box)`` is ``value`` (e.g. ``{"phi": 1, "psi": 1}`` for ``phi + psi``)."""
    return Condition(tuple((k, float(c)) for k, c in coefs.items()), float(value), angle)


def matrix_boxes(prefix: str, symbol: str, rows: int, cols: int, decimals: int = 4) -> tuple[Box, ...]:
    """Boxes ``PREFIX_ij`` for every entry of a matrix (``symbol``: its LaTeX)."""
    return tuple(Box(f"{prefix}_{i}{j}", f"$({symbol})_{{{i}{j}}}$", decimals, cell=(i, j))
                 for i in range(1, rows + 1) for j in range(1, cols + 1))


def matrix_conditions(prefix: str, M, rows: int, cols: int) -> tuple[Condition, ...]:
    """Every entry of ``M`` (its first ``rows`` x ``cols``) in the boxes of :func:`matrix_boxes`."""
    return tuple(value_box(f"{prefix}_{i + 1}{j + 1}", M[i][j]) for i in range(rows) for j in range(cols))


def matrix_group(name: str, title: str, symbol: str, M, rows: int, cols: int, wrong=()) -> Group:
    """The group of every entry of ``M`` (its first ``rows`` x ``cols``), with the near misses
    ``wrong``: ``(matrix, hint)`` pairs."""
    return Group(name, title, matrix_boxes(name, symbol, rows, cols),
                 (Alternative(matrix_conditions(name, M, rows, cols)),),
                 tuple(Alternative(matrix_conditions(name, W, rows, cols), hint) for W, hint in wrong), symbol)


def degree_misses(alternatives, keys, hint=None) -> tuple[Alternative, ...]:
    """The near misses "the same angles in degrees" of each alternative, for the boxes ``keys``."""
    hint = hint or DEGREE_HINT
    out = []
    for alt in alternatives:
        conds = tuple(Condition(c.terms, math.degrees(c.value), False, DEGREE_TOL, DEGREE_PERIOD) for c in alt.conditions
                      if len(c.terms) == 1 and c.terms[0][0] in keys and isinstance(c.value, float) and c.angle
                      and abs(c.value) > DEGREE_MIN)
        if conds:
            out.append(Alternative(conds, hint))
    return tuple(out)


# ------------------------------------------------------------------ grading
def _holds(cond: Condition, tols: dict, values: dict):
    """True, False, or None when a box it needs is empty (the same steps as check-answer.js)."""
    vals = [values.get(k) for k in cond.keys]
    if any(v is None for v in vals):
        return None
    if isinstance(cond.value, str):
        return vals[0] == cond.value
    if any(isinstance(v, str) for v in vals):
        return False
    total = 0.0
    tol = 0.0
    for (k, c), v in zip(cond.terms, vals):
        total += c * v
        tol += abs(c) * tols[k]
    if cond.tol is not None:
        tol = cond.tol
    diff = total - cond.value
    if not math.isfinite(diff):          # "1e999" typed: never right
        return False
    period = 2 * math.pi if cond.angle else cond.period
    if period:
        diff = diff - period * math.floor(diff / period + 0.5)
    return abs(diff) <= tol * (1 + SLACK)


def _score(alt: Alternative, tols, values):
    held = [_holds(c, tols, values) for c in alt.conditions]
    return (False not in held, held.count(True)), held


def grade_group(group: Group, typed: dict) -> dict:
    """One group's verdict: ``{"status", "boxes", "hint"}`` (see :meth:`AnswerKey.grade`)."""
    tols = {b.key: b.tol for b in group.boxes}
    values = {b.key: parse_typed(typed.get(b.key)) for b in group.boxes}
    filled = [k for k, v in values.items() if v is not None]
    if not filled:
        return {"status": "empty", "boxes": {b.key: "empty" for b in group.boxes}, "hint": ""}
    best, best_score, best_held = None, None, None
    for alt in group.right:
        score, held = _score(alt, tols, values)
        if best is None or score > best_score:
            best, best_score, best_held = alt, score, held
    right = any(all(h is True for h in _score(alt, tols, values)[1]) for alt in group.right)
    boxes = {}
    for b in group.boxes:
        if values[b.key] is None:
            boxes[b.key] = "empty"
            continue
        decided = [h for c, h in zip(best.conditions, best_held) if b.key in c.keys and h is not None]
        boxes[b.key] = "pending" if not decided else ("right" if all(decided) else "wrong")
    hint = ""
    if not right:
        for miss in group.misses:
            held = [_holds(c, tols, values) for c in miss.conditions]
            if held and all(h is True for h in held):
                hint = miss.hint
                break
    status = "right" if right else ("wrong" if len(filled) == len(group.boxes) or "wrong" in boxes.values()
                                    else "incomplete")
    return {"status": status, "boxes": boxes, "hint": hint}


@dataclasses.dataclass(frozen=True)
class Report:
    """The verdict on typed answers: ``right`` (every box of the groups asked is right),
    ``groups`` (name -> ``right``, ``wrong``, ``incomplete`` or ``empty``), ``boxes``
    (key -> ``right``, ``wrong``, ``empty`` or ``pending``: its condition needs an empty box)
    and ``hints`` (for the wrong groups)."""

    right: bool
    groups: dict
    boxes: dict
    hints: list
    titles: dict = dataclasses.field(default_factory=dict, repr=False)    #: group name -> its title
    members: dict = dataclasses.field(default_factory=dict, repr=False)   #: group name -> its box keys

    def text(self) -> str:
        """The verdict in words, group by group."""
        lines = []
        for name, status in self.groups.items():
            lines.append(f"{self.titles[name]}: {MARKS[status]}")
            wrong = [k for k in self.members[name] if self.boxes[k] == "wrong"]
            if wrong:
                lines.append("  wrong: " + ", ".join(wrong))
        lines += [f"Hint: {h}" for h in self.hints]
        return "\n".join(lines)

    def _repr_markdown_(self) -> str:
        return "\n\n".join(self.text().split("\n"))


@dataclasses.dataclass(frozen=True)
class AnswerKey:
    """The answer key of one exercise for one set of data: its groups."""

    exercise: str
    groups: tuple[Group, ...]

    def group(self, name: str) -> Group:
        """The group named ``name``."""
        return next(g for g in self.groups if g.name == name)

    def grade(self, typed: dict, groups=None) -> Report:
        """The verdict on ``typed`` (box key -> a string as typed, or a number), for the groups
        named in ``groups`` (default: every group)."""
        chosen = [g for g in self.groups if groups is None or g.name in groups]
        if groups is not None:
            unknown = set(groups) - {g.name for g in chosen}
            if unknown:
                raise ValueError(f"groups: expected names of {', '.join(g.name for g in self.groups)}, "
                                 f"got {', '.join(sorted(unknown))}.")
        results = {g.name: grade_group(g, typed) for g in chosen}
        boxes = {k: v for r in results.values() for k, v in r["boxes"].items()}
        return Report(right=all(r["status"] == "right" for r in results.values()),
                      groups={n: r["status"] for n, r in results.items()}, boxes=boxes,
                      hints=[r["hint"] for r in results.values() if r["hint"]],   # a right group has none
                      titles={g.name: g.title for g in chosen},
                      members={g.name: tuple(b.key for b in g.boxes) for g in chosen})

    def to_json(self) -> dict:
        """The key as the Practice pages' script reads it: per group its boxes (from which the
        script builds the form: key, label, decimals, the cases to pick from, a matrix entry's
        cell), their tolerances, its right alternatives and its near misses."""
        def cond(c):
            out = {"terms": [[k, c_] for k, c_ in c.terms], "value": c.value}
            if c.angle:
                out["angle"] = True
            if c.tol is not None:
                out["tol"] = c.tol
            if c.period is not None:
                out["period"] = c.period
            return out

        def box(b):
            out = {"key": b.key, "label": b.label, "decimals": b.decimals, "asked": b.asked}
            if b.choices:
                out["choices"] = list(b.choices)
            if b.cell:
                out["cell"] = list(b.cell)
            return out

        return {"exercise": self.exercise, "marks": MARKS, "groups": [
            {"name": g.name, "title": g.title, "symbol": g.symbol, "boxes": [box(b) for b in g.boxes],
             "tols": {b.key: b.tol for b in g.boxes},
             "right": [[cond(c) for c in a.conditions] for a in g.right],
             "misses": [{"hint": m.hint, "conditions": [cond(c) for c in m.conditions]} for m in g.misses]}
            for g in self.groups]}

    def dumps(self) -> str:
        """:meth:`to_json` as compact JSON text (floats as their shortest repr: the same in JavaScript)."""
        return json.dumps(self.to_json(), separators=(",", ":"))


def _distinct(group: Group) -> Group:
    """``group`` without the near misses that its answer itself meets (the values of its first
    right alternative, typed: a mistake that gives the answer, such as R_if^T of a symmetric
    R_if or J_m n_me^2 when n_el = 1, is no near miss)."""
    right = {c.keys[0]: c.value for c in group.right[0].conditions if len(c.terms) == 1}
    tols = {b.key: b.tol for b in group.boxes}
    misses = tuple(m for m in group.misses if not all(_holds(c, tols, right) is True for c in m.conditions))
    return dataclasses.replace(group, misses=misses)


def key_of(exercise: str, data: dict, solution) -> AnswerKey:
    """The answer key of ``exercise`` for ``data`` (strings), from its
    :class:`~robotics1.exam.Solution` (Exercise 5: a list, one per target): the specification's
    groups (``Exercise.grading``), each without the near misses its answer meets."""
    from . import spec_of

    if isinstance(solution, (list, tuple)):
        answers, result = [s.answers for s in solution], [s.result for s in solution]
    else:
        answers, result = solution.answers, solution.result
    return AnswerKey(exercise, tuple(_distinct(g) for g in spec_of(exercise).grading(data, answers, result)))


def answer_key(exercise: str, data: dict | None = None) -> AnswerKey:
    """The answer key of ``exercise`` for ``data`` (its data as strings, as ``robotics1 solve``
    and the data file hold them; Exercise 5: ``L`` and ``targets``, a list of
    ``{p_x, p_y, p_z, alpha}``), or for the exam's own data when ``data`` is None: :func:`~robotics1.exam.grading.key_of`
    its solution."""
    from . import exam_data, load_data, solution

    if exercise == "ex5":
        if data is None:
            table = load_data()["ex5"]
            names = ("p_x", "p_y", "p_z", "alpha")
            data = {"L": table["L"], "targets": [dict(zip(names, (p.strip() for p in t.split(","))))
                                                 for t in table["targets"].values()]}
        return key_of("ex5", data, [solution("ex5", {"L": data["L"], **t}) for t in data["targets"]])
    data = exam_data(exercise) if data is None else data
    return key_of(exercise, data, solution(exercise, data))
