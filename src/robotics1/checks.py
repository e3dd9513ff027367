"""Checks that a computed result agrees with a value printed in a text.

The book asserts every number of the official solution with
:func:`assert_printed`: the value computed by the book's own code must round
to what the solution prints, at the precision it prints. A wrong result then
fails the notebook even after its outputs are re-pinned.

Examples
--------
>>> assert_printed(0.35355339, 0.3536, decimals=4)
>>> assert_printed([0.5, -0.70710678], [0.5000, -0.7071], decimals=4)
>>> assert_printed(0.3540, 0.3536, decimals=4, name="R[0, 1]")
Traceback (most recent call last):
...
AssertionError: R[0, 1]: computed 0.354 does not match the printed 0.3536 at 4 decimals (|difference| 0.0004 > 5e-05).
"""

from __future__ import annotations

import numpy as np
import sympy as sp

__all__ = ["assert_printed"]


def _to_float_array(x, what: str) -> np.ndarray:
    if isinstance(x, (sp.MatrixBase, sp.Basic)):
        try:
            return np.array(sp.N(x, 30).tolist() if isinstance(x, sp.MatrixBase) else float(sp.N(x, 30)),
                            dtype=float)
        except TypeError as err:  # a free symbol is left
            raise ValueError(f"Expected {what} to be a number, got the expression {x}.") from err
    return np.asarray(x, dtype=float)


def assert_printed(value, printed, decimals: int, name: str | None = None,
                   slack: float = 1e-12) -> None:
    """Assert that ``value`` rounds to ``printed`` at ``decimals`` decimals.

    Parameters
    ----------
    value : number, array_like, sympy expression or Matrix
        What the book computed.
    printed : number or array_like
        What the text prints, copied digit for digit.
    decimals : int
        How many decimals the text prints; the tolerance is half a unit in
        the last printed place, ``0.5 * 10**-decimals``.
    name : str, optional
        Named in the error message.
    slack : float, optional
        Added to the tolerance so that a value lying exactly half-way (a
        printed 0.5 ulp) is not failed by binary rounding. Default 1e-12.

    Raises
    ------
    AssertionError
        Saying which entry differs, by how much, and what was allowed.
    ValueError
        When the two shapes differ or the value still holds a free symbol.
    """
    label = name or "value"
    v = _to_float_array(value, label)
    p = np.asarray(printed, dtype=float)
    if v.shape != p.shape:
        raise ValueError(f"{label}: computed shape {v.shape} differs from the printed shape {p.shape}.")
    tol = 0.5 * 10.0 ** (-decimals) + slack
    diff = np.abs(v - p)
    if np.all(diff <= tol):
        return
    idx = np.unravel_index(int(np.argmax(diff)), diff.shape)  # () for a scalar
    where = f"{label}[{', '.join(str(int(i)) for i in idx)}]" if idx else label
    raise AssertionError(
        f"{where}: computed {v[idx]:.6g} does not match the printed {p[idx]:.6g} at {decimals} decimals "
        f"(|difference| {diff[idx]:.2g} > {0.5 * 10.0 ** (-decimals):.2g})."
    )
