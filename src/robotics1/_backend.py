"""One dispatch between numbers and symbols, used by every formula in the package.

Every formula of the package is written once, against a :class:`Backend`:

* with float (or int, or numpy) inputs it computes with :mod:`numpy` and
  returns float ``numpy`` arrays;
* with any :mod:`sympy` input (a symbol, an exact ``Rational``, ``sympy.pi``)
  it computes with :mod:`sympy` and returns ``sympy.Matrix`` / expressions,
  ready to simplify, substitute and pretty-print in a notebook.

This is the only module that decides which of the two is used (the
spatialmath-python pattern, kept in one place so it cannot drift).

Examples
--------
>>> import sympy as sp
>>> from robotics1._backend import backend
>>> backend(0.5).name, backend(sp.Symbol("q")).name
('numeric', 'symbolic')
>>> bk = backend(sp.pi / 2)
>>> bk.cos(sp.pi / 2), bk.matrix([[1, 0], [0, 1]]).shape
(0, (2, 2))
>>> backend(0.0).matrix([[1, 0], [0, 1]]).dtype
dtype('float64')
"""

from __future__ import annotations

import math
import numbers

import numpy as np
import sympy as sp

__all__ = ["Backend", "NUMERIC", "SYMBOLIC", "backend", "is_symbolic", "as_real"]


def is_symbolic(*values) -> bool:
    """True when any of ``values`` (searched through lists, tuples and object
    arrays) is a sympy object."""
    for v in values:
        if isinstance(v, (sp.Basic, sp.MatrixBase)):
            return True
        if isinstance(v, (list, tuple)) and is_symbolic(*v):
            return True
        if isinstance(v, np.ndarray) and v.dtype == object and is_symbolic(*v.ravel()):
            return True
    return False


class Backend:
    """The elementary functions and matrix constructors of one arithmetic."""

    def __init__(self, name: str):
        self.name = name
        self.symbolic = name == "symbolic"
        if self.symbolic:
            self.sin, self.cos, self.tan = sp.sin, sp.cos, sp.tan
            self.sqrt, self.atan2, self.acos = sp.sqrt, sp.atan2, sp.acos
            self.pi = sp.pi
        else:
            self.sin, self.cos, self.tan = np.sin, np.cos, np.tan
            self.sqrt, self.atan2, self.acos = np.sqrt, np.arctan2, np.arccos
            self.pi = np.pi

    def matrix(self, rows):
        """A ``sympy.Matrix`` (symbolic) or a float ``numpy`` array (numeric)."""
        if self.symbolic:
            return sp.Matrix(rows)
        return np.array(rows, dtype=float)

    def eye(self, n: int):
        return sp.eye(n) if self.symbolic else np.eye(n)

    def zeros(self, rows: int, cols: int = 1):
        return sp.zeros(rows, cols) if self.symbolic else np.zeros((rows, cols))

    def simplify(self, x):
        """``sympy.simplify`` on symbols (element-wise on matrices); identity on numbers."""
        if not self.symbolic:
            return x
        if isinstance(x, sp.MatrixBase):
            return x.applyfunc(sp.simplify)
        return sp.simplify(x)

    def __repr__(self) -> str:
        return f"Backend({self.name!r})"


NUMERIC = Backend("numeric")
SYMBOLIC = Backend("symbolic")


def backend(*values) -> Backend:
    """The backend for a formula whose inputs are ``values``: symbolic as soon
    as one of them is a sympy object, numeric otherwise."""
    return SYMBOLIC if is_symbolic(*values) else NUMERIC


def as_real(value, name: str):
    """Check that ``value`` is a real scalar (finite number or sympy expression)
    and return it: a float for numbers, the expression itself for symbols.

    Raises
    ------
    ValueError
        For non-scalars, complex numbers, NaN and infinities, saying what was
        expected and what was given.

    Examples
    --------
    >>> as_real(2, "r")
    2.0
    >>> as_real(float("nan"), "r")
    Traceback (most recent call last):
    ...
    ValueError: Expected r to be a finite real number, got nan.
    """
    if isinstance(value, sp.Basic):
        if value.is_real is False or value.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
            raise ValueError(f"Expected {name} to be a finite real number, got {value!r}.")
        return value
    if isinstance(value, np.ndarray) and value.shape == ():
        value = value.item()
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"Expected {name} to be a finite real number, got {value!r}.")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"Expected {name} to be a finite real number, got {value!r}.")
    return value
