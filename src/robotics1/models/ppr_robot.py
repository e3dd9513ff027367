r"""The planar PPR robot of Exercise 3: DH chain, joint ranges, workspace map.

Two prismatic joints (``q1`` along ``y_w``, ``q2`` along ``x_w``) carry a
revolute joint ``q3`` and the last link of length ``L``; the tool point is

.. math:: p = (q_2 - L\sin q_3,\; q_1 + L\cos q_3,\; 0).

The workspace is the rectangle of the prismatic joints swept by the arc of
the last link: with :math:`(u, v) = (q_2, q_1)` and the direction of the
link from ``x_w``, :math:`\varphi = q_3 + \pi/2`,
:math:`p = (u, v) + L(\cos\varphi, \sin\varphi)`, the form of
:func:`robotics1.workspace.rectangle_arc_workspace`.

Examples
--------
>>> to_workspace((1.0, 2.0, 0.0))
(2.0, 1.0, 1.5707963267948966)
>>> W = workspace(0.5, (0.5, 2.0), (0.5, 2.5), (-3 * np.pi / 4, 0.0))
>>> round(W.area, 4)
5.5285
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from .._backend import inputs
from ..dh import DHChain, DHLink
from ..transforms import transform_from
from ..validation import positive, value_range, vector
from ..workspace import rectangle_arc_workspace

__all__ = ["dh_chain", "joint_ranges", "phi_range", "to_workspace", "from_workspace",
           "workspace"]


def dh_chain(L):
    """Table 2 of the solution as a :class:`robotics1.dh.DHChain`, with the
    base transform :math:`{}^wT_0` (``z_0`` along ``y_w``, joint 1's axis) and
    the tool transform :math:`{}^3T_e` (``z_e`` the approach along the link,
    ``y_e`` across it, at the tool point P = O_3); ``L`` a number or a symbol.

    Examples
    --------
    >>> import sympy as sp
    >>> dh_chain(sp.Symbol("L", positive=True)).table()
    Matrix([
    [-pi/2, 0, q1,     0],
    [-pi/2, 0, q2, -pi/2],
    [    0, L,  0,    q3]])
    """
    _, (L,) = inputs({"L": positive(L, "L")})
    table = [
        DHLink(-sp.pi / 2, 0, 0, 0, "P"),           # d_1 = q1
        DHLink(-sp.pi / 2, 0, 0, -sp.pi / 2, "P"),  # d_2 = q2, theta_2 fixed
        DHLink(0, L, 0, 0, "R"),                    # theta_3 = q3
    ]
    e_x, e_y, e_z = sp.eye(3).col(0), sp.eye(3).col(1), sp.eye(3).col(2)
    base = transform_from(sp.Matrix.hstack(e_z, e_x, e_y), [0, 0, 0])   # (x_0, y_0, z_0) = (z_w, x_w, y_w)
    tool = transform_from(sp.Matrix.hstack(e_z, -e_y, e_x), [0, 0, 0])  # (x_e, y_e, z_e) = (z_3, -y_3, x_3)
    return DHChain(table, base=base, tool=tool)


def joint_ranges(q1_range, q2_range, q3_range) -> tuple:
    """The three joint ranges ``((q1m, q1M), (q2m, q2M), (q3m, q3M))``, checked."""
    return tuple(value_range(r, name) for r, name in ((q1_range, "q1_range"), (q2_range, "q2_range"),
                                                     (q3_range, "q3_range")))


def phi_range(q3_range) -> tuple:
    """The directions of the last link from ``x_w``: ``q3_range + pi/2``."""
    bk, ((lo, hi),) = inputs({"q3_range": value_range(q3_range, "q3_range")})
    return lo + bk.pi / 2, hi + bk.pi / 2


def to_workspace(q) -> tuple:
    """Joints ``(q1, q2, q3)`` -> the workspace form ``(u, v, phi) = (q2, q1, q3 + pi/2)``."""
    bk, ((q1, q2, q3),) = inputs({"q": vector(q, "q", 3)})
    return q2, q1, q3 + bk.pi / 2


def from_workspace(w):
    """``(u, v, phi)`` -> joints ``(q1, q2, q3) = (v, u, phi - pi/2)``; an
    array of shape (m, 3) (e.g. :meth:`~robotics1.workspace.WorkspaceBoundary.preimage`)
    gives an array of shape (m, 3)."""
    if isinstance(w, np.ndarray) and w.ndim == 2:
        if w.shape[1] != 3:
            raise ValueError(f"Expected (u, v, phi) rows of shape (m, 3), got shape {w.shape}.")
        _, (rows,) = inputs({"w": w}, symbolic=False)
        return np.array([from_workspace(row) for row in rows]).reshape(len(rows), 3)  # (0, 3) for no rows
    bk, ((u, v, phi),) = inputs({"w": vector(w, "w", 3)})
    return v, u, phi - bk.pi / 2


def workspace(L, q1_range, q2_range, q3_range, check_size: bool = True):
    """The exact workspace boundary (a :class:`robotics1.workspace.WorkspaceBoundary`)
    for the link length ``L`` and the joint ranges (numbers or symbols)."""
    (q1m, q1M), (q2m, q2M), q3r = joint_ranges(q1_range, q2_range, q3_range)
    return rectangle_arc_workspace((q2m, q2M), (q1m, q1M), L, phi_range(q3r), check_size=check_size)
