"""Argument checks: the one place where the package checks what it is given.

Every public function checks its arguments with these functions, so every
bad input raises a ``ValueError`` in one style, ``"Expected <what>, got
<what was given>."``. A check returns the value it checked, in the type it
was given (ints stay ints, sympy stays sympy); turning values into one
arithmetic is :func:`robotics1._backend.inputs`' job.

Examples
--------
>>> positive(0.5, "r")
0.5
>>> positive(-1, "r")
Traceback (most recent call last):
...
ValueError: Expected r to be positive, got -1.
>>> vector((1, 2), "p", 3)
Traceback (most recent call last):
...
ValueError: Expected p to hold 3 real numbers, got (1, 2).
>>> tolerance(float("nan"))
Traceback (most recent call last):
...
ValueError: Expected tol to be a finite real number >= 0, got nan.
"""

from __future__ import annotations

import math
import numbers

import numpy as np
import sympy as sp

__all__ = [
    "real",
    "number",
    "positive",
    "tolerance",
    "integer",
    "choice",
    "vector",
    "matrix",
    "value_range",
    "finite",
    "short",
]


def finite(result, name: str, given, what: str):
    """``result`` when every number in it is finite, else the ``ValueError``
    that names the datum ``name`` whose value ``given`` makes ``what`` (the
    quantity computed) overflow to infinity or lose itself to NaN.

    The check after a formula whose value is not representable as a float
    for extreme data (``1e200**2``, ``1e300 / 1e-300``). ``result`` is a
    number, a numpy array, a (nested) list or a sympy object (exact numbers
    are refused only when infinite or NaN).

    Examples
    --------
    >>> finite(2.0 ** 10, "x", 2.0, "x**10")
    1024.0
    >>> finite(1e200 * 1e200, "p_x", 1e200, "p_x**2")
    Traceback (most recent call last):
    ...
    ValueError: Expected p_x such that p_x**2 is finite, got 1e+200.
    """
    if not _all_finite(result):
        raise ValueError(f"Expected {name} such that {what} is finite, got {short(given)}.")
    return result


def _all_finite(value) -> bool:
    if isinstance(value, sp.MatrixBase):
        return all(_all_finite(v) for v in value)
    if isinstance(value, sp.Basic):
        return not value.has(sp.nan, sp.zoo, sp.oo, -sp.oo)
    if isinstance(value, (list, tuple)):
        return all(_all_finite(v) for v in value)
    arr = np.asarray(value)
    if arr.dtype == object:
        return all(_all_finite(v) for v in arr.ravel())
    return bool(np.isfinite(arr).all())


def short(value, width: int = 80) -> str:
    """``repr(value)``, cut to ``width`` characters (a message stays readable)."""
    text = repr(value)
    return text if len(text) <= width else text[:width - 3] + "..."


def real(value, name: str):
    """A finite real scalar: a Python/numpy number (returned as ``int`` or
    ``float``) or a sympy expression that is not known to be non-real or
    infinite (returned unchanged).

    Examples
    --------
    >>> real(2, "x"), real(np.float64(0.5), "x")
    (2, 0.5)
    >>> real(True, "x")
    Traceback (most recent call last):
    ...
    ValueError: Expected x to be a finite real number, got True.
    """
    if isinstance(value, sp.Basic):
        if value.is_real is False or value.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
            raise ValueError(f"Expected {name} to be a finite real number, got {short(value)}.")
        return value
    if isinstance(value, np.ndarray) and value.shape == ():
        value = value.item()
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"Expected {name} to be a finite real number, got {short(value)}.")
    if isinstance(value, numbers.Integral):
        return int(value)
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"Expected {name} to be a finite real number, got {value!r}.")
    return value


def number(value, name: str) -> float:
    """A finite real number as a ``float`` (exact sympy constants such as
    ``sqrt(2)`` are evaluated; a free symbol is refused).

    Examples
    --------
    >>> number(sp.pi, "a") == math.pi
    True
    >>> number(sp.Symbol("L"), "L")
    Traceback (most recent call last):
    ...
    ValueError: Expected L to be a number (not a free symbol), got L.
    """
    value = real(value, name)
    try:
        return float(value)
    except TypeError as err:
        raise ValueError(f"Expected {name} to be a number (not a free symbol), got {short(value)}.") from err


def positive(value, name: str, allow_zero: bool = False):
    """A real scalar ``> 0`` (``>= 0`` with ``allow_zero``), type kept. A
    sympy expression is refused when sympy knows it is not positive
    (non-negative)."""
    value = real(value, name)
    word = "non-negative" if allow_zero else "positive"
    if isinstance(value, sp.Basic):
        bad = value.is_nonnegative is False if allow_zero else value.is_positive is False
    else:
        bad = value < 0 if allow_zero else value <= 0
    if bad:
        raise ValueError(f"Expected {name} to be {word}, got {short(value)}.")
    return value


def tolerance(value, name: str = "tol") -> float:
    """A tolerance: a finite real number ``>= 0``, as a float (NaN would turn a
    check off silently, a negative value would make every ``<= tol`` false)."""
    bad = f"Expected {name} to be a finite real number >= 0, got {short(value)}."
    try:
        checked = number(value, name)
    except ValueError:
        raise ValueError(bad) from None
    if checked < 0:
        raise ValueError(bad)
    return checked


def integer(value, name: str, minimum: int | None = None) -> int:
    """A whole number (``int``, numpy or sympy integer, or an integral float)
    ``>= minimum``, as an ``int``."""
    ok = isinstance(value, (numbers.Integral, sp.Integer)) and not isinstance(value, bool)
    if not ok and isinstance(value, (numbers.Real, sp.Number)) and not isinstance(value, bool):
        ok = math.isfinite(float(value)) and float(value).is_integer()
    if not ok or (minimum is not None and int(value) < minimum):
        what = "a whole number" if minimum is None else f"a whole number >= {minimum}"
        raise ValueError(f"Expected {name} to be {what}, got {short(value)}.")
    return int(value)


def choice(value, name: str, options, what: str | None = None, case_insensitive: bool = True):
    """One of the strings ``options`` (the matching option is returned, in its
    own case); ``what`` describes them in the message (default: the list)."""
    if isinstance(value, str):
        for option in options:
            if value == option or case_insensitive and value.lower() == option.lower():
                return option
    what = what or "one of " + ", ".join(repr(o) for o in options)
    raise ValueError(f"Expected {name} to be {what}, got {short(value)}.")


def vector(value, name: str, n: int) -> list:
    """The ``n`` components of a list, tuple, array (shape (n,), (n, 1) or
    (1, n)) or sympy vector, each checked by :func:`real`. Anything else (a
    set, a dict, a scalar) is refused: its order is not the components'."""
    items = None
    if isinstance(value, sp.MatrixBase):
        items = list(value) if 1 in value.shape else None
    elif isinstance(value, np.ndarray):
        ok = value.ndim == 1 or value.ndim == 2 and 1 in value.shape
        items = list(value.ravel()) if ok else None
    elif isinstance(value, (list, tuple)):
        items = list(value)
    if items is None or len(items) != n:
        raise ValueError(f"Expected {name} to hold {n} real numbers, got {short(value)}.")
    return [real(v, f"{name}[{i}]") for i, v in enumerate(items)]


def matrix(value, name: str, shape: tuple) -> list:
    """The entries of a ``shape`` matrix (nested lists, array or sympy
    Matrix) as nested lists, each checked by :func:`real`."""
    if isinstance(value, sp.MatrixBase):
        got, rows = tuple(value.shape), value.tolist()
    else:
        try:
            arr = np.asarray(value, dtype=object)
        except ValueError:  # ragged nested lists
            arr = None
        got = None if arr is None else arr.shape
        rows = None if arr is None else arr.tolist()
    if got != tuple(shape):
        raise ValueError(f"Expected {name} to be a {shape[0]}x{shape[1]} matrix, got shape {got}.")
    return [[real(v, f"{name}[{i}, {j}]") for j, v in enumerate(row)] for i, row in enumerate(rows)]


def value_range(value, name: str, strict: bool = False) -> tuple:
    """A ``(low, high)`` pair of real scalars with ``low <= high`` (``<`` with
    ``strict``); with symbols, refused only when sympy can tell it is reversed."""
    try:
        lo, hi = value
    except (TypeError, ValueError) as err:
        raise ValueError(f"Expected {name} to be a (low, high) pair, got {short(value)}.") from err
    lo, hi = real(lo, f"{name} low"), real(hi, f"{name} high")
    gap = hi - lo
    if isinstance(gap, sp.Basic):
        bad = gap.is_positive is False if strict else gap.is_negative is True
    else:
        bad = gap <= 0 if strict else gap < 0
    if bad:
        sign = "<" if strict else "<="
        raise ValueError(f"Expected {name} to be (low, high) with low {sign} high, got ({lo}, {hi}).")
    return lo, hi
