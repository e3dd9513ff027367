r"""The rolling cylinder of Exercise 2: its pose after rolling and turning.

A cylinder of height ``h`` and radius ``r`` lies on the ground (the plane
``z_w = 0``) with its axis along ``x_w`` and one face in the plane
``x_w = 0``; its frame :math:`RF_c` sits at the centre with ``z_c`` along the
axis, ``x_c`` along ``y_w`` and ``y_c`` along ``z_w``. It then

1. rolls without slipping by ``d`` along the current ``x_c`` (a turn of
   :math:`-d/r` about ``z_c``, so :math:`T_d = T_x(d) R_z(-d/r)`, both about
   current axes);
2. turns by :math:`\vartheta` about the fixed ``z_w`` (pre-multiplied);
3. spins by :math:`\varphi` about its own ``z_c`` (post-multiplied):

.. math:: {}^wT_c = R_z(\vartheta)\,{}^wT_{c,in}\,T_d\,R_z(\varphi).

Every function works on numbers (float arrays out) and on sympy symbols or
exact numbers (``sympy.Matrix`` out). The exam's data are in the exam's
specification (:mod:`robotics1.exam.ex2`) and its data file, not here.

Examples
--------
>>> import numpy as np
>>> np.round(cylinder_pose(0.5, 0.1, 1.5, np.pi / 3, -np.pi / 2), 4)[:3, 3]
array([-1.174 ,  0.9665,  0.1   ])
>>> import sympy as sp
>>> cylinder_pose(sp.Rational(1, 2), sp.Rational(1, 10), sp.Rational(3, 2), sp.pi / 3, -sp.pi / 2)[2, 3]
1/10
"""

from __future__ import annotations

from .._backend import inputs
from ..rotations import rot_z
from ..transforms import rotation_transform, transform_from
from ..validation import finite, positive

__all__ = ["initial_pose", "rolling", "cylinder_pose"]

def initial_pose(h, r):
    """:math:`{}^wT_{c,in}`: RF_c at the centre ``(h/2, 0, r)``; ``x_c`` along
    ``y_w``, ``y_c`` along ``z_w``, ``z_c`` along ``x_w``.

    Examples
    --------
    >>> initial_pose(0.5, 0.1)[:3, 3]
    array([0.25, 0.  , 0.1 ])
    """
    bk, (h, r) = inputs({"h": positive(h, "h"), "r": positive(r, "r")})
    columns = [[0, 0, 1], [1, 0, 0], [0, 1, 0]]  # rows of (x_c, y_c, z_c) = (y_w, z_w, x_w)
    return transform_from(bk.matrix(columns), [h / 2, 0, r])


def rolling(d, r):
    """:math:`T_d`: rolling without slipping by ``d`` along the current ``x_c``
    (a turn of :math:`\\alpha = -d/r` about ``z_c``).

    Examples
    --------
    >>> import sympy as sp
    >>> rolling(sp.pi / 20, sp.Rational(1, 10))[:2, :2]
    Matrix([
    [ 0, 1],
    [-1, 0]])
    """
    _, (d, r) = inputs({"d": d, "r": positive(r, "r")})
    angle = finite(-d / r, "d", d, f"the rolled angle d/r (r = {r})")
    return transform_from(rot_z(angle), [d, 0, 0])


def cylinder_pose(h, r, d, vartheta, varphi):
    r""":math:`{}^wT_c(h, r, d, \vartheta, \varphi) = R_z(\vartheta)\,{}^wT_{c,in}\,T_d\,R_z(\varphi)`."""
    _, (h, r, d, vartheta, varphi) = inputs({"h": h, "r": r, "d": d, "vartheta": vartheta, "varphi": varphi})
    T = rotation_transform("z", vartheta) @ initial_pose(h, r) @ rolling(d, r) @ rotation_transform("z", varphi)
    return finite(T, "d", d, f"the centre's position (h/2, d, r) turned by vartheta (h = {h}, r = {r})")
