"""What each live widget must display, computed by the Python package (for the tests).

Shared by ``tests/test_jsgen.py`` (the generated JavaScript in Node) and
``tests/browser/test_live.py`` (the widgets in the built book). For a
widget and the values its controls hold, :func:`expected` gives every result
line the widget shows, formatted as the notebook's widget prints it, from the
package's own functions and models. :func:`same_text` compares a displayed line with it: the
words exactly, every number to its printed digits.
"""

from __future__ import annotations

import functools
import math
import pathlib
import re

import numpy as np

from robotics1 import rotations
from robotics1.exam import spec_of
from robotics1.exam.ex3 import EXAM_Q3
from robotics1.models import gear_train, ppr_robot, rolling_cylinder
from robotics1.models import rppr_robot as rppr
from robotics1.printing import matrix_text
from robotics1.results import format_values

ROOT = pathlib.Path(__file__).resolve().parent.parent


def jsgen():
    from robotics1 import jsgen
    return jsgen


@functools.lru_cache(maxsize=None)
def generated() -> str:
    """The generated JavaScript module (once per test session; on disk, shared with the book
    build, until something it is generated from changes: robotics1.jsgen.generate_cached)."""
    return jsgen().generate_cached(cache=ROOT / "_build" / ".cache" / "jsgen")


@functools.lru_cache(maxsize=None)
def generated_practice() -> str:
    """The generated module of the Practice page that draws new sets (as :func:`generated`)."""
    return jsgen().generate_cached(cache=ROOT / "_build" / ".cache" / "jsgen", practice=True)


@functools.lru_cache(maxsize=None)
def specs(widget: str) -> dict:
    """The controls of the widget's notebook cell, as jsgen reads them."""
    return jsgen().widget_specs(widget)


#: a tuple as the widgets print it: the package's results.format_values (live.js's vecText)
vec_text = format_values


def expected(widget: str, v: dict) -> dict[str, str]:
    """The result lines (key -> text) the widget must show for control values
    ``v``, as the notebook's widget prints them, from the package's models."""
    if widget == "ex1":
        seq, axes = v["convention"]
        R = rotations.rotation_from_euler(seq, (v["a1"], v["a2"], v["a3"]), axes=axes)
        inv = rotations.euler_from_rotation(R, seq, axes=axes)
        family = (",  ".join(f"t = {t}: {vec_text(inv.family(float(t)))}" for t in (0, 1))
                  if inv.kind == "singular" else "—")
        return {"R": matrix_text(R), "inverse": inv.describe(4), "family": family,
                "axis_angle": rotations.axis_angle_from_rotation(R).describe(4)}
    if widget == "ex2":
        return {"wTc": matrix_text(rolling_cylinder.cylinder_pose(v["h"], v["r"], v["d"], v["vartheta"],
                                                                   v["varphi"]))}
    if widget == "ex3":
        frames = ppr_robot.dh_chain(v["L_"]).transforms((v["q1_"], v["q2_"], v["q3_deg"] * math.pi / 180))
        out = {"p": vec_text(np.asarray(frames[-1], float)[:2, 3])}
        try:
            W = ppr_robot.workspace(v["L_"], (v["q1_min"], v["q1_max"]), (v["q2_min"], v["q2_max"]),
                                    tuple(float(q) for q in EXAM_Q3))
            out["area"] = f"{float(W.area):.4f}"
        except ValueError:
            out["area"] = "— (needs q_iM − q_im > 2L for each joint)"
        return out
    if widget == "ex4":
        answers = gear_train.answers(v["r_m"], v["r_e"], v["r_l"], v["J_m_1e4"] * 1e-4, v["tau_m"],
                                     v["link_resolution"], v["pulse_rate"])
        labels = {a.name: a.label for a in spec_of("ex4").answers}
        return {labels[key]: f"{float(value):.6g}" for key, value in answers.items()}
    if widget == "ex5":
        res = rppr.inverse_kinematics((v["p_x"], v["p_y"], v["p_z"], v["alpha_d"]), v["L_len"])
        return {"kind": res.kind, "summary": res.describe()}
    raise ValueError(f"Expected a widget ex1 ... ex5, got {widget!r}.")


NUMBER = re.compile(r"[-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def _unit(text: str) -> float:
    """One unit of the last printed digit of a number as printed."""
    mant, _, exp = text.lower().partition("e")
    decimals = len(mant.split(".")[1]) if "." in mant else 0
    unit = 10.0 ** -decimals
    if exp:
        unit *= 10.0 ** int(exp)
    return unit


def same_text(shown: str, want: str, ignore_tiny_exponent: bool = True, either_pi: bool = False,
              same_decimals: bool = False) -> str | None:
    """None when ``shown`` equals ``want`` in its words and, number by number,
    to the printed digits (one unit of the last digit: the two sides round
    the same value computed in two orders of floating-point operations);
    otherwise what differs. A number printed in e-notation below 1e-9 (the
    rounding noise of a singular measure such as sigma = 1.2e-17) is only
    compared as 'tiny'. With ``either_pi``, an angle of pi may print with either sign
    (on the branch cut of atan2, two routes give pi and -pi at a rounding's distance); with
    ``same_decimals``, each number must be printed to as many decimals as the package's."""
    a, b = NUMBER.findall(shown), NUMBER.findall(want)
    if NUMBER.sub("#", shown) != NUMBER.sub("#", want):
        return f"words differ: shown {shown!r}, package {want!r}"
    if len(a) != len(b):
        return f"number count differs: shown {shown!r}, package {want!r}"
    for x, y in zip(a, b):
        if same_decimals and _unit(x) != _unit(y):
            return f"{x} shown, {y} from the package: other decimals (in {want!r})"
        fx, fy = float(x), float(y)
        if ignore_tiny_exponent and "e" in x.lower() and abs(fx) < 1e-9 and abs(fy) < 1e-9:
            continue
        if either_pi and x.lstrip("-") == y.lstrip("-") and abs(abs(fx) - math.pi) <= _unit(x):
            continue
        if abs(fx - fy) > 1.0001 * max(_unit(x), _unit(y)):
            return f"{x} shown, {y} from the package (in {want!r})"
    return None


# ------------------------------------------------------------------ the new-set page (practice.js)
@functools.lru_cache(maxsize=None)
def _variant_solutions(seed: int) -> tuple[dict, dict]:
    from robotics1 import exam, variants

    data = variants.draw(seed)["data"]
    sols = {ex: exam.solution(ex, data[ex]) for ex in ("ex1", "ex2", "ex3", "ex4")}
    sols["ex5"] = [exam.solution("ex5", {"L": data["ex5"]["L"], **t}) for t in data["ex5"]["targets"]]
    return data, sols


def variant_answers(seed: int) -> tuple[dict, dict]:
    """The data of ``seed``'s practice variant and the package's answers (``robotics1.exam.solve``;
    Exercise 5: one per target), computed once per test process."""
    data, sols = _variant_solutions(seed)
    answers = {ex: s.answers for ex, s in sols.items() if ex != "ex5"}
    answers["ex5"] = [s.answers for s in sols["ex5"]]
    return data, answers


def variant_keys(seed: int) -> dict:
    """The package's answer keys of ``seed``'s practice variant, by exercise: each an
    :class:`~robotics1.exam.grading.AnswerKey` (``robotics1.exam.grading.key_of``), from the
    solutions of :func:`variant_answers` (solved once per test process)."""
    from robotics1.exam.grading import key_of

    data, sols = _variant_solutions(seed)
    return {ex: key_of(ex, data[ex], sol) for ex, sol in sols.items()}


def printed_answers(seed: int) -> dict:
    """What the new-set page prints as ``seed``'s answers, by exercise (a list: Exercise 5's one per
    target): ``robotics1.exam.format_text`` at 4 decimals, Exercise 5 without the package's
    diagnostics ``margin`` and ``reason``, which the page does not print."""
    from robotics1.exam.text import format_text

    _, answers = variant_answers(seed)
    out = {ex: [format_text(ex, answers[ex], 4)] for ex in ("ex1", "ex2", "ex3", "ex4")}
    out["ex5"] = [format_text("ex5", {k: v for k, v in a.items() if k not in ("margin", "reason")}, 4)
                  for a in answers["ex5"]]
    return out
