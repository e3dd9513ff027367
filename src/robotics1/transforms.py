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

import numbers

import numpy as np
import sympy as sp

from ._backend import as_real, backend
from .rotations import CHECK_TOL, _tolerance, check_rotation, rot_axis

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


def _shape_of(M):
    if isinstance(M, sp.MatrixBase):
        return tuple(M.shape)
    try:
        return np.shape(np.asarray(M, dtype=object))
    except ValueError:  # ragged nested lists
        return None


def _scalar(value, name):
    """A checked real scalar; integers stay integers so that symbolic results
    keep exact 0 and 1 (``as_real`` alone would turn them into floats)."""
    checked = as_real(value, name)
    if isinstance(value, numbers.Integral) and not isinstance(value, (bool, sp.Basic)):
        return int(value)
    return checked


def _rows(M, shape, name):
    """The entries of ``M`` as nested lists of checked scalars, after checking its shape."""
    got = _shape_of(M)
    if got != shape:
        raise ValueError(f"Expected {name} to be a {shape[0]}x{shape[1]} matrix, got shape {got}.")
    rows = M.tolist() if isinstance(M, sp.MatrixBase) else np.asarray(M, dtype=object).tolist()
    return [[_scalar(v, f"{name} entry") for v in row] for row in rows]


def _vector3(p, name):
    """The three components of ``p`` (a list, a 1D/column array or a sympy column/row)."""
    items = list(p) if isinstance(p, sp.MatrixBase) else None
    if items is None:
        try:
            arr = np.asarray(p, dtype=object)
        except ValueError:
            arr = None
        if arr is None or arr.size != 3 or arr.ndim > 2 or (arr.ndim == 2 and 1 not in arr.shape):
            shape = None if arr is None else arr.shape
            raise ValueError(f"Expected {name} to be a 3-vector, got shape {shape}.")
        items = list(arr.ravel())
    if len(items) != 3:
        raise ValueError(f"Expected {name} to be a 3-vector, got {len(items)} components.")
    return [_scalar(v, f"{name} component") for v in items]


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
    rows = _rows(R, (3, 3), "R")
    pos = _vector3(p, "p")
    bk = backend(rows, pos)
    return bk.matrix([rows[i] + [pos[i]] for i in range(3)] + [[0, 0, 0, 1]])


def _check_4x4(T):
    got = _shape_of(T)
    if got != (4, 4):
        raise ValueError(f"Expected a 4x4 homogeneous transform, got shape {got}.")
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
    pos = [_scalar(x, "x"), _scalar(y, "y"), _scalar(z, "z")]
    bk = backend(pos)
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
    if isinstance(value, sp.Basic):
        if value.free_symbols:
            return sp.simplify(value) == 0
        return abs(float(sp.N(value, 30))) <= tol
    return abs(float(value)) <= tol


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
    tol = _tolerance(tol, "tol")
    rows = _rows(_check_4x4(T), (4, 4), "T")
    bk = backend(rows)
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
    return transform_from(Rt, -(Rt @ M[:3, 3]))
