"""Printing numbers the way the exam's solution prints them.

Examples
--------
>>> print_matrix([[0.5, -0.70710678], [1e-17, 1.0]])
[[  0.5000  -0.7071]
 [  0.0000   1.0000]]
"""

from __future__ import annotations

import numpy as np

from ._backend import inputs
from .validation import integer

__all__ = ["matrix_text", "print_matrix"]


def matrix_text(M, decimals: int = 4) -> str:
    """The numeric matrix ``M`` (array, nested lists or sympy Matrix without
    free symbols) as text, each entry rounded to ``decimals`` decimals in a
    column of fixed width (``-0.0000`` shown as ``0.0000``)."""
    decimals = integer(decimals, "decimals", minimum=0)
    _, (rows,) = inputs({"M": M}, symbolic=False)
    A = np.round(np.array(rows), decimals) + 0.0  # floats already (numeric backend)
    width = decimals + 4
    return np.array2string(A, formatter={"float": lambda x: f"{x:{width}.{decimals}f}"})


def print_matrix(M, decimals: int = 4) -> None:
    """Print :func:`matrix_text` of ``M``."""
    print(matrix_text(M, decimals))
