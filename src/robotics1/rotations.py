"""Rotations: elementary rotations and the skew-symmetric matrix.

Convention: a rotation matrix ``R_ab`` maps coordinates in frame b to
coordinates in frame a (its columns are b's unit axes expressed in a).

Every function works on floats (float ``numpy`` array out) and on sympy
symbols (``sympy.Matrix`` out) from one definition.

Examples
--------
>>> import sympy as sp
>>> rot_z(sp.Symbol("a"))
Matrix([
[cos(a), -sin(a), 0],
[sin(a),  cos(a), 0],
[     0,       0, 1]])
>>> rot_x(0.0)
array([[ 1.,  0.,  0.],
       [ 0.,  1., -0.],
       [ 0.,  0.,  1.]])
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from ._backend import as_real, backend

__all__ = ["rot_x", "rot_y", "rot_z", "rot_axis", "skew"]


def rot_x(angle):
    r"""Elementary rotation about x by ``angle`` [rad].

    .. math:: R_x(\theta) = \begin{pmatrix} 1 & 0 & 0 \\ 0 & c & -s \\ 0 & s & c \end{pmatrix}

    Returns
    -------
    R : array, shape (3, 3) or sympy.Matrix
    """
    angle = as_real(angle, "angle")
    bk = backend(angle)
    c, s = bk.cos(angle), bk.sin(angle)
    return bk.matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(angle):
    r"""Elementary rotation about y by ``angle`` [rad].

    .. math:: R_y(\theta) = \begin{pmatrix} c & 0 & s \\ 0 & 1 & 0 \\ -s & 0 & c \end{pmatrix}

    Returns
    -------
    R : array, shape (3, 3) or sympy.Matrix
    """
    angle = as_real(angle, "angle")
    bk = backend(angle)
    c, s = bk.cos(angle), bk.sin(angle)
    return bk.matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(angle):
    r"""Elementary rotation about z by ``angle`` [rad].

    .. math:: R_z(\theta) = \begin{pmatrix} c & -s & 0 \\ s & c & 0 \\ 0 & 0 & 1 \end{pmatrix}

    Returns
    -------
    R : array, shape (3, 3) or sympy.Matrix
    """
    angle = as_real(angle, "angle")
    bk = backend(angle)
    c, s = bk.cos(angle), bk.sin(angle)
    return bk.matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


_ELEMENTARY = {"x": rot_x, "y": rot_y, "z": rot_z}


def rot_axis(axis: str, angle):
    """Elementary rotation about the coordinate axis ``axis`` ("x", "y" or "z").

    Examples
    --------
    >>> import numpy as np
    >>> np.allclose(rot_axis("Y", 0.3), rot_y(0.3))
    True
    >>> rot_axis("w", 0.3)
    Traceback (most recent call last):
    ...
    ValueError: Expected axis to be one of 'x', 'y', 'z', got 'w'.
    """
    key = axis.lower() if isinstance(axis, str) else axis
    if key not in _ELEMENTARY:
        raise ValueError(f"Expected axis to be one of 'x', 'y', 'z', got {axis!r}.")
    return _ELEMENTARY[key](angle)


def skew(v):
    r"""Skew-symmetric matrix ``S(v)`` with ``S(v) @ w == cross(v, w)``.

    .. math:: S(v) = \begin{pmatrix} 0 & -v_z & v_y \\ v_z & 0 & -v_x \\ -v_y & v_x & 0 \end{pmatrix}

    Parameters
    ----------
    v : array_like, shape (3,), or sympy.Matrix

    Examples
    --------
    >>> skew([1, 2, 3])
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    """
    items = list(v) if not isinstance(v, sp.MatrixBase) else list(v)
    if isinstance(v, np.ndarray):
        items = list(v.ravel()) if v.size == 3 else items
    if len(items) != 3:
        raise ValueError(f"Expected a 3-vector, got {len(items)} components.")
    x, y, z = (as_real(c, "vector component") for c in items)
    bk = backend(x, y, z)
    return bk.matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])
