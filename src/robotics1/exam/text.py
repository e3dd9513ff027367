"""The exercises as text: the answers of ``robotics1 solve`` (``--decimals``), and the parts of
an exercise's page (:class:`PageText`) that each specification's ``texts`` writes."""

from __future__ import annotations

import decimal
import math
import re

import sympy as sp

from ..printing import matrix_rows_text, number_text
from .parse import parse_value

__all__ = ["format_text", "PageText", "datum_latex", "decimals_for", "fill", "statement_fields"]

_EXTRAS = ("fixed", "margin", "reason")


def _fmt(x, decimals):
    return number_text(x, decimals)


def _rows(M, decimals, indent="  "):
    return matrix_rows_text(M, decimals, indent)


def format_text(exercise: str, answers: dict, decimals: int = 4) -> str:
    """The answers as readable text, at ``decimals`` decimals."""
    from . import ANSWERS

    lines = []
    for key in ANSWERS[exercise] + tuple(k for k in _EXTRAS if k in answers and k not in ANSWERS[exercise]):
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


def datum_latex(value) -> str:
    r"""A datum in LaTeX: plain decimals as typed (``"7.1e-4"`` written out, ``0.00071``),
    expressions typeset, a vector's components (``"0, -sqrt(2)/2, sqrt(2)/2"``) separated by
    commas. The browser's ``draw.js`` writes the variants' data alike (``R1DRAW.datumLatex``).

    >>> datum_latex("0.35"), datum_latex("7.1e-4"), datum_latex("-3*pi/4"), datum_latex("1, -2, 0")
    ('0.35', '0.00071', '- \\frac{3 \\pi}{4}', '1, -2, 0')
    """
    text = str(value).strip()
    if "," in text:
        return ", ".join(datum_latex(c) for c in text.split(","))
    try:
        float(text)
    except ValueError:
        return sp.latex(parse_value(text))
    return format(decimal.Decimal(text), "f") if "e" in text.lower() else text


def fill(template: str, fields: dict) -> str:
    """``template`` with each ``<<name>>`` replaced by ``fields[name]`` (a statement's data; the
    marks cannot be confused with LaTeX's braces). The browser's ``draw.js`` fills the same
    templates (:func:`robotics1.jsgen.draw_tables`)."""
    def one(m):
        if m.group(1) not in fields:
            raise KeyError(f"Expected a value for <<{m.group(1)}>>, got fields {sorted(fields)}.")
        return str(fields[m.group(1)])
    return re.sub(r"<<(\w+)>>", one, template)


def statement_fields(d: dict) -> dict:
    """Every datum of an exercise's data in LaTeX (:func:`datum_latex`), by its key."""
    return {k: datum_latex(v) for k, v in d.items() if not isinstance(v, (list, dict))}


def decimals_for(x, significant=4) -> int:
    """Decimals that give about ``significant`` digits (at least 0, at most 6)."""
    if x == 0:
        return 4
    return int(min(6, max(0, significant - 1 - math.floor(math.log10(abs(x))))))


class PageText:
    """The parts of one exercise of a variant's page: statement, figures, solution, checks (the
    answer boxes come from the exercise's answer key, :mod:`robotics1.exam.grading`)."""

    def __init__(self, number, title):
        self.number, self.title = number, title
        self.statement, self.solution, self.checks = "", "", []
        self.figures = []      # (role: "statement" | "solution", file, caption)
