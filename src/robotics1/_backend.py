"""One dispatch between numbers and symbols, used by every formula in the package.

Every formula of the package is written once, against a :class:`Backend`:

* with float (or int, or numpy) inputs it computes with :mod:`numpy` and
  returns float ``numpy`` arrays;
* with any :mod:`sympy` input (a symbol, an exact ``Rational``, ``sympy.pi``)
  it computes with :mod:`sympy` and returns ``sympy.Matrix`` / expressions,
  ready to simplify, substitute and pretty-print in a notebook.

:func:`inputs` is the one place where the inputs of a public function are
turned into its backend and its values: every public function of the package
calls it at its entry and no module converts on its own. With a symbolic
backend, Python ints become ``sympy.Integer`` (exact), sympy numbers stay as
they are and Python floats become ``sympy.Float`` (a float stays a float);
with the numeric backend every value becomes a Python ``float``.

Examples
--------
>>> import sympy as sp
>>> from robotics1._backend import backend, inputs
>>> backend(0.5).name, backend(sp.Symbol("q")).name
('numeric', 'symbolic')
>>> bk, (a, b) = inputs({"a": 40, "b": sp.Rational(1, 2)})
>>> bk.name, a / b
('symbolic', 80)
>>> bk, (a, b) = inputs({"a": 40, "b": 0.5})
>>> bk.name, a / b
('numeric', 80.0)
>>> bk, (v,) = inputs({"v": [1, sp.Symbol("x"), 0.5]})
>>> v
[1, x, 0.500000000000000]
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from .validation import real

__all__ = ["Backend", "NUMERIC", "SYMBOLIC", "backend", "is_symbolic", "inputs"]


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
            self.sin, self.cos, self.sqrt, self.atan2 = sp.sin, sp.cos, sp.sqrt, sp.atan2
            self.pi = sp.pi
        else:
            self.sin, self.cos, self.sqrt, self.atan2 = np.sin, np.cos, np.sqrt, np.arctan2
            self.pi = np.pi

    def matrix(self, rows):
        """A ``sympy.Matrix`` (symbolic) or a float ``numpy`` array (numeric)."""
        if self.symbolic:
            return sp.Matrix(rows)
        return np.array(rows, dtype=float)

    def eye(self, n: int):
        return sp.eye(n) if self.symbolic else np.eye(n)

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


def _checked(value, name):
    """``value`` with every scalar checked real (nested lists, arrays and
    sympy matrices become nested lists; the scalars keep their type)."""
    if isinstance(value, sp.MatrixBase):
        value = value.tolist()
    elif isinstance(value, np.ndarray):  # a 0-d array too: tolist() gives its scalar
        value = value.tolist()
    if isinstance(value, (list, tuple)):
        return [_checked(v, f"{name}[{i}]") for i, v in enumerate(value)]
    return real(value, name)


def _converted(value, bk: Backend, name: str):
    if isinstance(value, list):
        return [_converted(v, bk, f"{name}[{i}]") for i, v in enumerate(value)]
    if bk.symbolic:
        return sp.sympify(value)  # int -> Integer, float -> Float, sympy unchanged
    try:
        return float(value)
    except TypeError as err:  # a free symbol under a numeric backend
        raise ValueError(f"Expected {name} to be a number (not a free symbol), got {value!r}.") from err


def inputs(values: dict, symbolic: bool | None = None):
    """The backend of a formula and its inputs converted to it: the one
    conversion of the package.

    Parameters
    ----------
    values : dict
        ``{name: value}`` of the inputs, in order; a value is a real scalar
        (number or sympy expression) or a (nested) list, tuple, array or
        sympy Matrix of them. The names go into the error messages.
    symbolic : bool, optional
        Force the arithmetic (``None``: symbolic as soon as one input is a
        sympy object). A numeric backend refuses free symbols.

    Returns
    -------
    bk : Backend
    converted : list
        The values in the order given, scalars converted (see the module
        docstring), sequences as nested lists.

    Raises
    ------
    ValueError
        For a value that is not a finite real (see
        :func:`robotics1.validation.real`), or a free symbol forced numeric.

    Examples
    --------
    >>> import sympy as sp
    >>> inputs({"x": 2})[1], inputs({"x": 2}, symbolic=True)[1]
    ([2.0], [2])
    >>> inputs({"x": float("nan")})
    Traceback (most recent call last):
    ...
    ValueError: Expected x to be a finite real number, got nan.
    """
    checked = [_checked(v, name) for name, v in values.items()]
    bk = backend(*checked) if symbolic is None else (SYMBOLIC if symbolic else NUMERIC)
    return bk, [_converted(v, bk, name) for v, name in zip(checked, values)]
