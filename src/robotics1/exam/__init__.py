r"""The exam's five exercises as functions of their data: solve any data.

Each exercise of the midterm of 22 November 2024 is specified once, in a
module of this package (:mod:`robotics1.exam.ex1` ... :mod:`robotics1.exam.ex5`,
each an :class:`robotics1.exam.spec.Exercise`): its data (keys, units,
assumptions, the grids variants draw from), its answers, its explorer's
controls, how it is solved (by the package's models and topic modules: no
formula is written here), how an answer is checked independently, and how new
data are drawn. :func:`solve` takes named data (the keys of ``./run solve``,
listed in :data:`KEYS`) and returns every answer as plain numbers, lists and
strings (JSON-ready); :func:`solution` also gives the package's own result
objects:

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
:class:`~robotics1.exam.DataError`, whose one-line message names the datum.

The exam's own data are in the package's ``exam/data/midterm-2024-11-22.toml``
(:func:`load_data`, :mod:`robotics1.exam.datafile`); the chapters and
``./run solve`` read them from there.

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

import dataclasses
import re

from . import ex1 as _ex1
from . import ex2 as _ex2
from . import ex3 as _ex3
from . import ex4 as _ex4
from . import ex5 as _ex5
from .datafile import DATA_FILE, load_data
from .parse import parse_value, parse_vector
from .spec import DataError, Exercise
from .text import format_text

__all__ = ["EXERCISES", "KEYS", "ANSWERS", "DATA_FILE", "DataError", "Solution", "spec_of", "parse_value",
           "parse_data", "load_data", "exam_data", "exam_values", "exam_targets", "solve", "solution", "format_text"]

#: Each exercise's specification, by key.
#:
#: :meta hide-value:
EXERCISES: dict[str, Exercise] = {m.SPEC.key: m.SPEC for m in (_ex1, _ex2, _ex3, _ex4, _ex5)}

#: The data keys of each exercise, in the order of the exam's text.
KEYS = {key: spec.keys for key, spec in EXERCISES.items()}

#: The answers of each exercise, in the order they are printed.
ANSWERS = {key: tuple(a.name for a in spec.answers) for key, spec in EXERCISES.items()}


def spec_of(exercise: str) -> Exercise:
    """The specification of ``exercise`` (``"ex1"`` ... ``"ex5"``), or a DataError naming the choices."""
    if exercise not in EXERCISES:
        raise DataError(f"exercise: expected one of {', '.join(EXERCISES)}, got {exercise!r}.")
    return EXERCISES[exercise]


def parse_data(exercise: str, data: dict) -> dict:
    """The exercise's data, each parsed exactly (a vector: a tuple).

    Raises
    ------
    DataError
        For an unknown exercise, a missing or unknown key, or a value that is
        not a number or an expression of numbers.
    """
    spec = spec_of(exercise)
    keys = spec.keys
    unknown = [k for k in data if k not in keys]
    if unknown:
        name = unknown[0] if str(unknown[0]).isidentifier() else repr(unknown[0])   # one line, even for "a\nb"
        raise DataError(f"{name}: unknown key for {exercise} (its keys: {' '.join(keys)}).")
    missing = [k for k in keys if k not in data]
    if missing:
        raise DataError(f"{missing[0]}: missing for {exercise} (give {' '.join(f'{k}=...' for k in missing)}).")
    return {d.key: (parse_vector(data[d.key], d.key, d.size) if d.size > 1 else parse_value(data[d.key], d.key))
            for d in spec.data}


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
        if target not in targets:
            raise DataError(f"target: expected one of {', '.join(targets)}, got {target!r}.")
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
    return {name: parse_vector(text, name, 4) for name, text in targets.items()}


def _as_data_error(spec: Exercise, err: ValueError) -> DataError:
    """A ``ValueError`` of the package's checks as a DataError in the user's
    words: its internal names replaced by the keys, the first key named in front."""
    names = spec.package_names
    text = str(err)
    if names:
        pattern = re.compile(r"(?<![\w\[])(" + "|".join(map(re.escape, sorted(names, key=len, reverse=True)))
                             + r")(?![\w\[])")
        text = pattern.sub(lambda m: names[m.group(1)], text)
    named = re.search(r"(?<![\w\[])(" + "|".join(map(re.escape, spec.keys)) + r")(?![\w\[])", text)
    key = named.group(1) if named else spec.key
    return DataError(f"{key}: {text[:1].lower()}{text[1:]}")


@dataclasses.dataclass(frozen=True)
class Solution:
    """One exercise solved: the data (exact), the answers (JSON-ready, the fields of
    ``robotics1 solve --json``) and the package's own result object (Exercise 1's
    ``RPYSolution``, Exercise 2's pose, Exercise 3's ``ArcWorkspace``, Exercise 4's
    exact answers, Exercise 5's ``RPPRInverse``)."""

    exercise: str
    values: dict
    answers: dict
    result: object

    def check(self, data: dict) -> list:
        """The exercise's independent check of these answers (an ``AssertionError`` if one fails)."""
        return EXERCISES[self.exercise].check(data, self.answers, self.result)


def solution(exercise: str, data: dict) -> Solution:
    """``exercise`` solved for ``data`` (key -> string or number): a :class:`Solution`.

    Raises
    ------
    DataError
        Naming the datum that is missing, unknown or breaks the exercise's assumptions.
    """
    spec = spec_of(exercise)
    values = parse_data(exercise, data)
    spec.check_data(values)
    try:
        answers, result = spec.compute(**values)
    except DataError:
        raise
    except ValueError as err:   # a check of the package: named in the user's keys
        raise _as_data_error(spec, err) from None
    return Solution(exercise, values, answers, result)


def solve(exercise: str, data: dict) -> dict:
    """Every answer of ``exercise`` for ``data`` (key -> string or number), JSON-ready.

    The answers are those of :data:`ANSWERS` (plus a few extras: Exercise 1's
    normalised ``axis_unit`` and, when singular, ``fixed``; Exercise 5's
    ``margin`` and ``reason``), as floats, ints, strings and lists;
    :func:`solution` keeps the package's result objects too.

    Raises
    ------
    DataError
        Naming the datum that is missing, unknown or breaks the exercise's assumptions.
    """
    return solution(exercise, data).answers
