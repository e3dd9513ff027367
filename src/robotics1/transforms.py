r"""Homogeneous transforms: build, split, invert and check 4x4 rototranslations.

Convention: ``T_ab`` maps homogeneous coordinates in frame b to frame a,

.. math:: {}^a\boldsymbol{T}_b = \begin{pmatrix} {}^a\boldsymbol{R}_b & {}^a\boldsymbol{p}_b \\
          \boldsymbol{0}^T & 1 \end{pmatrix},

so transforms compose with the matrix product ``@`` (``T_ac = T_ab @ T_bc``;
it works for ``numpy`` arrays and for ``sympy.Matrix``). A motion about a
*fixed* (world) axis pre-multiplies the current pose, a motion about a
*current* (moving) axis post-multiplies it.

Every function works on floats (float ``numpy`` array out) and on sympy
symbols (``sympy.Matrix`` out) from one definition. The rotations themselves
come from :mod:`robotics1.rotations`.

Examples
--------
>>> import sympy as sp
>>> a, d = sp.symbols("alpha d", real=True)
>>> transform_from(rotation_transform("z", a)[:3, :3], [d, 0, 0])
Matrix([
[cos(alpha), -sin(alpha), 0, d],
[sin(alpha),  cos(alpha), 0, 0],
[         0,           0, 1, 0],
[         0,           0, 0, 1]])
>>> import numpy as np
>>> T = rotation_transform("x", 0.3) @ translation(1.0, 2.0, 3.0)
>>> np.allclose(T @ invert_transform(T), np.eye(4))
True
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from ._backend import inputs
from .rotations import CHECK_TOL, check_rotation, rot_axis
from .validation import finite, matrix, tolerance, vector

__all__ = [
    "transform_from",
    "rotation_of",
    "position_of",
    "invert_transform",
    "translation",
    "rotation_transform",
    "check_transform",
]

# Default tolerance of the numeric checks: the one of rotations.check_rotation
# (CHECK_TOL = 1e-9, which accepts any matrix computed in floats and rejects a
# genuinely wrong one), used for the rotation block and for the last row.
DEFAULT_TOL = CHECK_TOL


def transform_from(R, p):
    r"""The homogeneous transform with rotation block ``R`` and translation ``p``.

    .. math:: \boldsymbol{T} = \begin{pmatrix} \boldsymbol{R} & \boldsymbol{p} \\
              \boldsymbol{0}^T & 1 \end{pmatrix}

    Parameters
    ----------
    R : array_like, shape (3, 3), or sympy.Matrix
        The rotation block (not checked here: see :func:`check_transform`).
    p : array_like, shape (3,), or sympy.Matrix (3x1)
        The position of the new frame's origin.

    Returns
    -------
    T : array, shape (4, 4), or sympy.Matrix
        Symbolic as soon as one entry of ``R`` or ``p`` is a sympy object.

    Examples
    --------
    >>> transform_from([[0, 0, 1], [1, 0, 0], [0, 1, 0]], [0.25, 0, 0.1])
    array([[0.  , 0.  , 1.  , 0.25],
           [1.  , 0.  , 0.  , 0.  ],
           [0.  , 1.  , 0.  , 0.1 ],
           [0.  , 0.  , 0.  , 1.  ]])
    >>> transform_from([[1, 0], [0, 1]], [0, 0, 0])
    Traceback (most recent call last):
    ...
    ValueError: Expected R to be a 3x3 matrix, got shape (2, 2).
    """
    bk, (rows, pos) = inputs({"R": matrix(R, "R", (3, 3)), "p": vector(p, "p", 3)})
    return bk.matrix([rows[i] + [pos[i]] for i in range(3)] + [[0, 0, 0, 1]])


def _check_4x4(T):
    """``T`` as a sympy Matrix or a numpy array, after checking its entries and shape."""
    matrix(T, "T", (4, 4))
    return T if isinstance(T, sp.MatrixBase) else np.asarray(T)


def rotation_of(T):
    """The rotation block ``T[:3, :3]`` of a homogeneous transform.

    Examples
    --------
    >>> rotation_of(translation(1.0, 2.0, 3.0))
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """
    return _check_4x4(T)[:3, :3]


def position_of(T):
    """The translation ``T[:3, 3]`` of a homogeneous transform: shape (3,) for
    arrays, a 3x1 ``sympy.Matrix`` for symbols.

    Examples
    --------
    >>> position_of(translation(1.0, 2.0, 3.0))
    array([1., 2., 3.])
    """
    return _check_4x4(T)[:3, 3]


def translation(x, y, z):
    r"""The pure translation by ``(x, y, z)``: identity rotation block.

    Examples
    --------
    >>> import sympy as sp
    >>> translation(0, sp.Symbol("d"), 0)[:3, 3].T
    Matrix([[0, d, 0]])
    """
    bk, pos = inputs({"x": x, "y": y, "z": z})
    return transform_from(bk.eye(3), pos)


def rotation_transform(axis: str, angle):
    r"""The elementary homogeneous rotation about the coordinate ``axis`` ("x", "y", "z").

    .. math:: \boldsymbol{T}_z(\theta) = \begin{pmatrix} \boldsymbol{R}_z(\theta) & \boldsymbol{0} \\
              \boldsymbol{0}^T & 1 \end{pmatrix}

    Examples
    --------
    >>> import sympy as sp
    >>> rotation_transform("z", sp.pi / 2)
    Matrix([
    [0, -1, 0, 0],
    [1,  0, 0, 0],
    [0,  0, 1, 0],
    [0,  0, 0, 1]])
    """
    return transform_from(rot_axis(axis, angle), [0, 0, 0])


def _is_zero(value, tol):
    """``|value| <= tol`` for numbers; exactly zero (after ``simplify``) for
    expressions with free symbols."""
    if isinstance(value, sp.Basic) and value.free_symbols:
        return sp.simplify(value) == 0
    return abs(float(value)) <= tol  # an exact constant: evaluated in double precision, like sp.N(value)


def check_transform(T, tol: float = DEFAULT_TOL):
    r"""Check that ``T`` is a homogeneous transform and return it.

    Checked: shape 4x4 with finite real (or sympy) entries; last row
    ``(0, 0, 0, 1)``: each numeric entry within ``tol`` of it, each entry with
    free symbols exactly (``sympy.simplify``); rotation block ``T[:3, :3]`` a
    rotation, by :func:`robotics1.rotations.check_rotation` with the same
    ``tol`` (orthonormal, :math:`\boldsymbol{R}^T\boldsymbol{R} = \boldsymbol{I}`,
    with :math:`\det\boldsymbol{R} = +1`; exact when the block has free
    symbols, which may take a moment on long expressions).

    Parameters
    ----------
    T : array_like, shape (4, 4), or sympy.Matrix
    tol : float, optional
        Largest accepted deviation of a numeric entry (default 1e-9, see
        ``DEFAULT_TOL``); a finite real number >= 0.

    Returns
    -------
    T : array, shape (4, 4) (float), or sympy.Matrix

    Raises
    ------
    ValueError
        Saying what was expected and what was found (for the rotation block,
        the message of :func:`~robotics1.rotations.check_rotation`).

    Examples
    --------
    >>> T = check_transform(rotation_transform("y", 0.4) @ translation(1.0, 0.0, 0.0))
    >>> check_transform([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]])
    Traceback (most recent call last):
    ...
    ValueError: Expected the last row of a homogeneous transform to be (0, 0, 0, 1), got (0, 0, 1, 1).
    >>> check_transform(np.diag([1.0, 1.0, -1.0, 1.0]))
    Traceback (most recent call last):
    ...
    ValueError: Expected det R = +1 (a rotation), got det R = -1 (a reflection).
    """
    tol = tolerance(tol, "tol")
    bk, (rows,) = inputs({"T": matrix(T, "T", (4, 4))})
    M = bk.matrix(rows)
    last = rows[3]
    if not all(_is_zero(v - w, tol) for v, w in zip(last, (0, 0, 0, 1))):
        shown = ", ".join(f"{v:g}" if isinstance(v, float) else str(v) for v in last)
        raise ValueError(f"Expected the last row of a homogeneous transform to be (0, 0, 0, 1), got ({shown}).")
    check_rotation(M[:3, :3], tol=tol)
    return M


def invert_transform(T, tol: float = DEFAULT_TOL):
    r"""The inverse of a homogeneous transform, from its structure (no general inverse):

    .. math:: \boldsymbol{T}^{-1} = \begin{pmatrix} \boldsymbol{R}^T & -\boldsymbol{R}^T\boldsymbol{p} \\
              \boldsymbol{0}^T & 1 \end{pmatrix}

    ``T`` is first checked with :func:`check_transform` (``tol`` is passed on),
    because the formula is wrong for a block that is not a rotation.

    Examples
    --------
    >>> import sympy as sp
    >>> d = sp.Symbol("d")
    >>> invert_transform(rotation_transform("z", sp.pi / 2) @ translation(d, 0, 0))
    Matrix([
    [ 0, 1, 0, -d],
    [-1, 0, 0,  0],
    [ 0, 0, 1,  0],
    [ 0, 0, 0,  1]])
    """
    M = check_transform(T, tol=tol)
    Rt = M[:3, :3].T
    with np.errstate(over="ignore", invalid="ignore"):   # a position beyond floats is refused just below
        p = -(Rt @ M[:3, 3])
    return transform_from(Rt, finite(p, "T", M[:3, 3], "the inverse's position -R^T p (p = the position given)"))
