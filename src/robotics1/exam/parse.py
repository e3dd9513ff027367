r"""Data as the user types them, parsed exactly and safely: numbers and expressions.

:func:`parse_value` turns ``"pi/6"``, ``"-3*pi/4"``, ``"7.1e-4"`` (the
rational 71/100000) or ``"sqrt(2)/2"`` into an exact sympy number, with
Python's ``ast`` (nothing is evaluated); :func:`parse_vector` does the same
for comma-separated vectors. Anything else raises :class:`~robotics1.exam.DataError`
naming the datum.
"""

from __future__ import annotations

import ast
import math

import numpy as np
import sympy as sp

from .spec import DataError

__all__ = ["parse_value", "parse_vector", "as_float", "close"]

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


def parse_vector(text, name: str, n: int) -> tuple:
    """``n`` exact numbers from a comma-separated string or a sequence (see :func:`parse_value`)."""
    if isinstance(text, (list, tuple)):
        parts = list(text)
    elif isinstance(text, str):
        parts = [p for p in text.split(",")]
    else:
        raise DataError(f"{name}: expected {n} comma-separated numbers, got {text!r}.")
    if len(parts) != n:
        raise DataError(f"{name}: expected {n} comma-separated numbers, got {len(parts)}: {text!r}.")
    return tuple(parse_value(p, f"{name}[{k}]") for k, p in enumerate(parts))


def as_float(text) -> float:
    """A datum (a string, a number) as a float, through :func:`parse_value`."""
    return float(parse_value(text))


def close(a, b, tol: float, what: str) -> float:
    """The largest difference of two arrays, or an ``AssertionError`` naming ``what`` beyond ``tol``."""
    err = float(np.max(np.abs(np.asarray(a, dtype=float) - np.asarray(b, dtype=float))))
    if not err <= tol:
        raise AssertionError(f"{what}: off by {err:.3g} (allowed {tol:g})")
    return err
