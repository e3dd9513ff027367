r"""The RPPR spatial robot of Exercise 5: task kinematics, classified inverse
kinematics, Jacobian and workspace.

The robot has the DH table (standard DH, joints R, P, P, R; the last link
has length ``L``)

=====  ==========  =====  =====  ==========
 i     alpha_i     a_i    d_i    theta_i
=====  ==========  =====  =====  ==========
 1     0           0      0      q1
 2     pi/2        0      q2     0
 3     0           0      q3     0
 4     0           L      0      q4
=====  ==========  =====  =====  ==========

and its task vector is the position of the origin of ``RF_4`` plus the angle
``q4`` (eq. (1) of the exam)

.. math::

    r(q) = \begin{pmatrix} p_x \\ p_y \\ p_z \\ \alpha \end{pmatrix}
         = \begin{pmatrix} q_3 \sin q_1 + L \cos q_1 \cos q_4 \\
                           -q_3 \cos q_1 + L \sin q_1 \cos q_4 \\
                           q_2 + L \sin q_4 \\ q_4 \end{pmatrix}.

The inverse problem :func:`inverse_kinematics` always names its class:

* ``"regular"``: two solutions ``q+`` (``q3 > 0``) and ``q-`` (``q3 < 0``);
* ``"singular-single"``: ``q3 = 0`` and one solution (the target lies on the
  cylinder ``p_x^2 + p_y^2 = L^2 cos^2 alpha``);
* ``"singular-infinite"``: ``q3 = 0`` and ``p_x = p_y = 0`` (so
  ``alpha = +-pi/2``): ``q1`` is free, ``q2, q3, q4`` are fixed;
* ``"none"``: the target is inside that cylinder, out of the workspace
  ``WS1(alpha)`` for this ``alpha``.

Examples
--------
>>> import numpy as np
>>> res = inverse_kinematics([2, 2, 4, -np.pi / 4], L=1.5)
>>> res.kind, np.round(res.solutions[0], 4).tolist()
('regular', [1.9718, 5.0607, 2.622, -0.7854])
>>> inverse_kinematics([0, 0, 3, np.pi / 2], L=1.5).kind
'singular-infinite'
>>> inverse_kinematics([1, 1, 2, 0], L=1.5).kind
'none'
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from functools import lru_cache
from typing import ClassVar

import numpy as np
import sympy as sp

from .._backend import NUMERIC, backend, inputs
from ..dh import DHChain, DHLink
from ..results import InverseSolution, format_values
from ..validation import finite, number, positive, tolerance, vector

__all__ = [
    "KINDS",
    "CLASSIFICATION",
    "classify",
    "fixed_joints",
    "q1_atan2_arguments",
    "RPPRInverse",
    "dh_chain",
    "task_vector",
    "branch",
    "inverse_kinematics",
    "jacobian",
    "jacobian_determinant",
    "ws1_radius",
    "in_ws1",
    "in_secondary_workspace",
    "reachable_alpha",
]

#: The four classes of the inverse problem, in the order of the exam's cases.
KINDS = ("regular", "singular-infinite", "none", "singular-single")

_margin, _spread, _tol = sp.symbols("margin spread tol", real=True)
#: How :func:`inverse_kinematics` decides the class: the first condition that holds names
#: it, on the signed distance ``margin = rho - |c|`` of the target from the singular
#: cylinder, ``spread = rho + |c|`` and the tolerance ``tol`` (sympy relations of the symbols
#: ``margin spread tol``). The live widgets' JavaScript is printed from this table
#: (:mod:`robotics1.jsgen`): the class is decided by the same conditions in both.
CLASSIFICATION = (
    ("none", _margin < -_tol),
    ("singular-infinite", (_margin <= _tol) & (_spread <= _tol)),
    ("singular-single", _margin <= _tol),
    ("regular", sp.true),
)
_CLASSIFIERS = tuple((kind, sp.lambdify((_margin, _spread, _tol), cond, "math")) for kind, cond in CLASSIFICATION)


def classify(margin: float, spread: float, tol: float) -> str:
    """The class of the inverse problem by :data:`CLASSIFICATION` (floats in, a kind of :data:`KINDS` out).

    Examples
    --------
    >>> classify(0.5, 2.5, 1e-9), classify(0.0, 3.0, 1e-9), classify(0.0, 0.0, 1e-9), classify(-1.0, 2.0, 1e-9)
    ('regular', 'singular-single', 'singular-infinite', 'none')
    """
    return next(kind for kind, holds in _CLASSIFIERS if holds(margin, spread, tol))


# Default tolerance [m] on the signed radial distance of the target from the
# singular cylinder sqrt(px^2+py^2) = L|cos(alpha)|. Well above the rounding
# of double-precision trigonometry at metre scale (~1e-16 m, e.g. L*cos(pi/2)
# = 9.2e-17), well below any physical resolution; a target classified
# singular within it is reproduced by forward kinematics to within it (the
# singular-infinite class asks rho + L|cos(alpha)| <= tol for that).
DEFAULT_TOL = 1e-9


def _check_L(L):
    return positive(L, "L")


def _target(r_d):
    return vector(r_d, "r_d", 4)


# --------------------------------------------------------------------------- #
# the model
# --------------------------------------------------------------------------- #
def dh_chain(L):
    """Table 1 as a :class:`robotics1.dh.DHChain`; ``L`` a number or a symbol.

    Each table entry is the constant offset; the joint variable adds to
    ``theta`` (revolute joints 1, 4) or ``d`` (prismatic joints 2, 3).

    Examples
    --------
    >>> import sympy as sp
    >>> dh_chain(sp.Symbol("L", positive=True)).table()
    Matrix([
    [   0, 0,  0, q1],
    [pi/2, 0, q2,  0],
    [   0, 0, q3,  0],
    [   0, L,  0, q4]])
    """
    _, (L,) = inputs({"L": _check_L(L)})
    return DHChain([
        DHLink(alpha=0, a=0, d=0, theta=0, joint="R"),
        DHLink(alpha=sp.pi / 2, a=0, d=0, theta=0, joint="P"),
        DHLink(alpha=0, a=0, d=0, theta=0, joint="P"),
        DHLink(alpha=0, a=L, d=0, theta=0, joint="R"),
    ])


class _Model:
    """``r(q)`` and ``J(q)`` derived once from :func:`dh_chain`, in template symbols
    (replaced all at once by :func:`_evaluate`, so a caller's own ``q1``... or
    ``L`` cannot clash with them)."""

    def __init__(self):
        self.q = tuple(sp.Symbol(f"q{i}", real=True) for i in range(1, 5))
        self.L = sp.Symbol("L", positive=True)
        T = dh_chain(self.L).fk(list(self.q))
        r = sp.Matrix([*T[:3, 3], self.q[3]])          # origin of RF_4 in RF_0, and alpha = q4
        self.r = (r, _lambdify(self, r))
        J = r.jacobian(sp.Matrix(self.q))               # J = dr/dq
        self.J = (J, _lambdify(self, J))


def _lambdify(model, M):
    f = sp.lambdify((*model.q, model.L), M.tolist(), "numpy")
    return lambda *args: np.array(f(*args), dtype=float)


@lru_cache(maxsize=None)
def _model() -> _Model:
    return _Model()


def _evaluate(formula, q, L):
    """A formula of :class:`_Model` at ``(q, L)``: float array (numbers) or sympy Matrix (symbols)."""
    expr, numeric = formula
    bk, (q, L) = inputs({"q": vector(q, "q", 4), "L": _check_L(L)})
    if not bk.symbolic:
        out = finite(numeric(*q, L), "q", q, f"r(q) and J(q) for L = {L!r}")
        return out.ravel() if out.shape[1] == 1 else out
    model = _model()
    return expr.xreplace({**dict(zip(model.q, q)), model.L: L})


def task_vector(q, L):
    r"""The task vector ``r(q) = (p_x, p_y, p_z, alpha)`` of eq. (1).

    The position of the origin of ``RF_4`` given by :func:`dh_chain` (its
    forward kinematics, derived once symbolically and reused, compiled, for
    numbers), followed by ``q4``.

    Parameters
    ----------
    q : sequence of 4, ``(q1, q2, q3, q4)`` [rad, m, m, rad]
        Numbers or sympy expressions.
    L : positive number or sympy symbol
        Length of the last link [m].

    Returns
    -------
    r : array, shape (4,) (numbers) or sympy.Matrix, shape (4, 1) (symbols)

    Examples
    --------
    >>> import sympy as sp
    >>> q = sp.symbols("q1:5"); L = sp.Symbol("L", positive=True)
    >>> task_vector(q, L).T
    Matrix([[L*cos(q1)*cos(q4) + q3*sin(q1), L*sin(q1)*cos(q4) - q3*cos(q1), L*sin(q4) + q2, q4]])
    >>> task_vector([0.0, 1.0, 0.0, 0.0], 1.5)
    array([1.5, 0. , 1. , 0. ])
    """
    return _evaluate(_model().r, q, L)


def branch(r_d, L, sign: int = +1):
    r"""One branch of the closed-form inverse kinematics, eqs. (2), (3), (5), (6).

    .. math::

        q_4 = \alpha, \quad q_2 = p_z - L\sin\alpha, \quad
        q_3 = \pm\sqrt{p_x^2 + p_y^2 - L^2\cos^2\alpha}, \\
        q_1 = \mathrm{atan2}\{p_y L\cos\alpha + p_x q_3,\;
                              p_x L\cos\alpha - p_y q_3\}.

    The bare formula, for symbols and for numbers: it is valid only where the
    problem is regular (``p_x^2 + p_y^2 > L^2\cos^2\alpha``). For numbers
    use :func:`inverse_kinematics`, which classifies first; here a target
    where the formula has no value (a negative radicand, or ``atan2(0, 0)``)
    raises instead of returning NaN.

    Parameters
    ----------
    r_d : sequence of 4, ``(p_x, p_y, p_z, alpha)``
    L : positive number or sympy symbol
    sign : {+1, -1}
        The sign of ``q3``.

    Returns
    -------
    q : array, shape (4,) or sympy.Matrix, shape (4, 1)

    Raises
    ------
    ValueError
        Bad ``r_d``, ``L`` or ``sign``; a target off the regular region where
        the formula has no value: ``p_x^2 + p_y^2 - L^2\cos^2\alpha < 0``
        (for numbers, or exact sympy numbers), or both ``atan2`` arguments 0.

    Examples
    --------
    >>> import sympy as sp
    >>> px, py, pz, a = sp.symbols("p_x p_y p_z alpha", real=True)
    >>> branch([px, py, pz, a], sp.Symbol("L", positive=True), -1)[2]
    -sqrt(-L**2*cos(alpha)**2 + p_x**2 + p_y**2)
    >>> branch([0, 0, 3, sp.pi / 2], sp.Rational(3, 2), +1)
    Traceback (most recent call last):
    ...
    ValueError: Expected a target where the regular branch is defined (atan2 arguments not both 0), got r_d = [0, 0, 3, pi/2] with q3 = 0, atan2(0, 0): q1 is undefined; use inverse_kinematics, which classifies the target.
    """
    if sign not in (1, -1):
        raise ValueError(f"Expected sign +1 or -1, got {sign!r}.")
    bk, ((px, py, pz, alpha), L) = inputs({"r_d": _target(r_d), "L": _check_L(L)})
    shown = [px, py, pz, alpha]
    with np.errstate(over="ignore", invalid="ignore"):   # floats: an overflow is refused just below
        c, q2, q4 = fixed_joints(pz, alpha, L, bk)
        radicand = _q3_squared(px, py, c)
    radicand = finite(radicand, "r_d", shown, "p_x^2 + p_y^2 - L^2 cos^2(alpha)")
    if (radicand.is_negative if bk.symbolic else radicand < 0):
        raise ValueError(
            "Expected a target in the regular region p_x^2 + p_y^2 >= L^2 cos^2(alpha), "
            f"got r_d = {shown} with p_x^2 + p_y^2 - L^2 cos^2(alpha) = {radicand} < 0; "
            "use inverse_kinematics, which classifies the target.")
    q3 = sign * bk.sqrt(radicand)
    with np.errstate(over="ignore", invalid="ignore"):
        y, x = q1_atan2_arguments(px, py, c, q3)
    y, x = finite([y, x], "r_d", shown, "the atan2 arguments of eq. (6)")
    if (y.is_zero and x.is_zero) if bk.symbolic else (y == 0 and x == 0):
        raise ValueError(
            "Expected a target where the regular branch is defined (atan2 arguments not both 0), "
            f"got r_d = {shown} with q3 = {q3}, atan2(0, 0): q1 is undefined; "
            "use inverse_kinematics, which classifies the target.")
    q = bk.matrix([[bk.atan2(y, x)], [q2], [q3], [q4]])
    return q if bk.symbolic else q.ravel()


def fixed_joints(pz, alpha, L, bk=None):
    """``c = L cos(alpha)``, and eqs. (2), (3): ``q2 = p_z - L sin(alpha)``, ``q4 = alpha``
    (numbers or sympy expressions; ``bk``: the backend, found from the arguments if not given).

    Examples
    --------
    >>> fixed_joints(4.0, 0.0, 1.5)
    (1.5, 4.0, 0.0)
    """
    bk = backend(pz, alpha, L) if bk is None else bk
    return L * bk.cos(alpha), pz - L * bk.sin(alpha), alpha


def _q3_squared(px, py, c):
    """``q3^2 = p_x^2 + p_y^2 - c^2`` (eq. (5)); products, not ``**``, so that a
    float square too large overflows to inf (refused by the caller) instead of
    raising ``OverflowError``."""
    return px * px + py * py - c * c


def q1_atan2_arguments(px, py, c, q3):
    """``(y, x)`` of eq. (6), ``q1 = atan2(y, x)``, with ``c = L cos(alpha)`` (:func:`fixed_joints`).

    Examples
    --------
    >>> q1_atan2_arguments(0.0, 1.5, 1.5, 0.0)
    (2.25, 0.0)
    """
    return py * c + px * q3, px * c - py * q3


# --------------------------------------------------------------------------- #
# classified inverse kinematics
# --------------------------------------------------------------------------- #
@dataclass(frozen=True, kw_only=True)
class RPPRInverse(InverseSolution):
    """The classified solution of the inverse kinematics of the RPPR robot,
    in the vocabulary of :class:`robotics1.results.InverseSolution`.

    Attributes
    ----------
    kind : {"regular", "singular-infinite", "singular-single", "none"}
    solutions : tuple of tuples of 4 floats
        ``(q+, q-)`` when regular (``q+`` has ``q3 > 0``), ``(q,)`` when
        singular-single, ``()`` otherwise.
    free : tuple of str
        ``("q1",)`` when singular-infinite (:meth:`family` gives the
        solution for a value of ``q1``), ``()`` otherwise.
    fixed : tuple of (str, float)
        Singular-infinite: ``(("q2", ...), ("q3", 0.0), ("q4", ...))``.
    reason : str
        Why this class, in words, with the numbers that decided it.
    measure : float
        The margin: signed distance [m] of the target from the singular
        cylinder, ``sqrt(p_x^2 + p_y^2) - L|cos(alpha)|``: positive outside
        (regular), negative inside (none), within ``tol`` of 0 singular.
    r_d, L : the data.
    """

    KINDS: ClassVar[tuple] = KINDS

    r_d: tuple
    L: float

    @property
    def q_plus(self):
        """``q+`` (``q3 > 0``) as an array, regular case only."""
        if self.kind != "regular":
            raise ValueError(f"Expected a regular result to have q+, got kind {self.kind!r}.")
        return np.array(self.solutions[0])

    @property
    def q_minus(self):
        """``q-`` (``q3 < 0``) as an array, regular case only."""
        if self.kind != "regular":
            raise ValueError(f"Expected a regular result to have q-, got kind {self.kind!r}.")
        return np.array(self.solutions[1])

    def family(self, t):
        """One member of the family of a singular-infinite result, for ``q1 = t``.

        Examples
        --------
        >>> res = inverse_kinematics([0, 0, 3, np.pi / 2], L=1.5)
        >>> [round(v, 4) for v in res.family(0.3)]
        [0.3, 1.5, 0.0, 1.5708]
        """
        q1 = number(self.free_value(t), "q1")
        fixed = dict(self.fixed)
        return (q1, fixed["q2"], fixed["q3"], fixed["q4"])

    def describe(self, decimals: int = 4) -> str:
        """The class and the solutions, in one line (``str`` adds the reason)."""
        if self.kind == "regular":
            plus, minus = (format_values(q, decimals) for q in self.solutions)
            return f"regular: q+ = {plus}, q- = {minus}"
        if self.kind == "singular-single":
            return f"singular-single: q = {format_values(self.solutions[0], decimals)}"
        return super().describe(decimals)


def inverse_kinematics(r_d, L, tol: float = DEFAULT_TOL) -> RPPRInverse:
    r"""Classified closed-form inverse kinematics of the RPPR robot.

    With :math:`c = L\cos\alpha`, :math:`\rho = \sqrt{p_x^2 + p_y^2}` and the
    signed distance :math:`m = \rho - |c|` of the target from the singular
    cylinder :math:`\rho = L|\cos\alpha|` (where :math:`q_3 = 0`):

    * :math:`m < -\mathrm{tol}`: ``"none"`` (inside the cylinder, eq. (5)
      would give an imaginary ``q3``);
    * :math:`\rho + |c| \le \mathrm{tol}` (so :math:`|m| \le \mathrm{tol}`):
      ``"singular-infinite"``, ``q3 = 0``, the target on ``z_0`` and
      :math:`\cos\alpha \approx 0`: ``q1`` is free;
    * :math:`|m| \le \mathrm{tol}`, :math:`\rho + |c| > \mathrm{tol}`:
      ``"singular-single"``, ``q3 = 0`` and
      :math:`q_1 = \mathrm{atan2}(p_y c, p_x c)` (here :math:`\rho > 0`
      and :math:`c \ne 0`);
    * :math:`m > \mathrm{tol}`: ``"regular"``, the formulas of :func:`branch` with both signs.

    Always ``q4 = alpha`` and ``q2 = p_z - L sin(alpha)``. Deciding on ``m``
    with a tolerance keeps rounding (``L cos(pi/2) = 9e-17``, so
    :math:`p_x^2+p_y^2-L^2\cos^2\alpha = -2\cdot10^{-32}` for a target on
    ``z_0``) from flipping the class; no ``atan2(0, 0)`` is ever evaluated.

    Parameters
    ----------
    r_d : sequence of 4 real numbers, ``(p_x, p_y, p_z, alpha)`` [m, m, m, rad]
    L : float > 0
        Length of the last link [m].
    tol : float >= 0, optional
        Tolerance [m] on ``m``; default 1e-9. Forward kinematics of a returned
        solution reproduces ``r_d`` to within ``tol`` (singular-single: the
        error is ``|m|``; singular-infinite, for every ``q1``: at most
        ``rho + |c|``), to rounding (regular).

    Returns
    -------
    RPPRInverse

    Raises
    ------
    ValueError
        ``r_d`` not 4 finite real numbers, ``L <= 0``, ``tol`` not a finite number ``>= 0``.

    Examples
    --------
    >>> res = inverse_kinematics([0, 1.5, 4, 0], L=1.5)
    >>> print(res)
    singular-single: q = (1.5708, 4.0000, 0.0000, 0.0000)  [q3 = 0: the target is on the cylinder px^2 + py^2 = L^2 cos^2(alpha) of radius 1.5 (margin 0)]
    >>> inverse_kinematics([0, 0, 3, np.pi / 2], L=1.5).free
    ('q1',)
    >>> inverse_kinematics([1, 1], L=1.5)
    Traceback (most recent call last):
    ...
    ValueError: Expected r_d to hold 4 real numbers, got [1, 1].
    """
    _, ((px, py, pz, alpha), L) = inputs({"r_d": _target(r_d), "L": _check_L(L)}, symbolic=False)
    tol = tolerance(tol)

    with np.errstate(over="ignore", invalid="ignore"):   # an overflow is refused just below
        c, q2, q4 = fixed_joints(pz, alpha, L, NUMERIC)
    c = float(c)
    q2 = finite(q2, "r_d[2]", pz, f"q2 = p_z - L sin(alpha) (L = {L!r}, alpha = {alpha!r})")
    rho = finite(math.hypot(px, py), "r_d", [px, py, pz, alpha], "the distance sqrt(p_x^2 + p_y^2) from z0")
    margin = rho - abs(c)
    common = dict(measure=margin, r_d=(px, py, pz, alpha), L=L, tol=tol)
    radius = f"{abs(c):.4g}"

    kind = classify(margin, rho + abs(c), tol)
    if kind == "none":
        return RPPRInverse(
            kind="none",
            reason=(f"out of the workspace WS1(alpha): sqrt(px^2 + py^2) = {rho:.4g} < L|cos(alpha)| = {radius}, "
                    f"q3^2 = px^2 + py^2 - L^2 cos^2(alpha) = {margin * (rho + abs(c)):.4g} < 0"),
            **common)
    if kind != "regular":
        # q1 free only where every q1 reproduces the target to within tol:
        # |(c cos q1, c sin q1) - (px, py)| <= |c| + rho
        if kind == "singular-infinite":
            return RPPRInverse(
                kind="singular-infinite", solutions=(), free=("q1",),
                fixed=(("q2", q2), ("q3", 0.0), ("q4", q4)),
                reason=(f"q3 = 0 and the target is on z0: sqrt(px^2 + py^2) + L|cos(alpha)| = {rho + abs(c):.2g} "
                        f"<= tol = {tol:g}, so q1 is undefined, any value solves"),
                **common)
        # eq. (6) with q3 = 0, atan2(py c, px c), written with the sign of c alone
        # (the same angle; py * c would overflow for huge targets and links)
        sign = math.copysign(1.0, c)
        q1 = math.atan2(sign * py, sign * px)
        q = (q1, q2, 0.0, q4)
        return RPPRInverse(
            kind="singular-single", solutions=(q,),
            reason=(f"q3 = 0: the target is on the cylinder px^2 + py^2 = L^2 cos^2(alpha) "
                    f"of radius {radius} (margin {margin:.2g})"),
            **common)
    # regular: eqs. (5), (6) for both signs, with q3^2 = rho^2 - c^2 written as
    # margin * (rho + |c|): near the cylinder rho^2 - c^2 cancels (it loses as many
    # digits as rho^2 / q3^2 has), while margin = rho - |c| is an exact float
    # difference of the two computed lengths (Sterbenz), so q3 keeps full precision
    # so q3 keeps full precision (_sqrt_product: the product cannot overflow).
    # q1 = atan2(y, x) of eq. (6), with y, x bilinear in (px, py) and (c, q3):
    # atan2 is the same for both pairs scaled by powers of 2 (exact in floats),
    # so they are scaled to about 1 and their products never overflow
    q3_abs = _sqrt_product(margin, rho + abs(c)) if math.isfinite(rho + abs(c)) \
        else _sqrt_product(margin, 0.5 * rho + 0.5 * abs(c)) * math.sqrt(2.0)
    e_p, e_q = math.frexp(rho)[1], math.frexp(max(abs(c), q3_abs))[1]
    ps = [math.ldexp(v, -e_p) for v in (px, py)]
    sols = tuple((NUMERIC.atan2(*q1_atan2_arguments(*ps, math.ldexp(c, -e_q), math.ldexp(s * q3_abs, -e_q))), q2,
                  s * q3_abs, q4) for s in (+1, -1))
    return RPPRInverse(
        kind="regular", solutions=sols,
        reason=f"sqrt(px^2 + py^2) = {rho:.4g} > L|cos(alpha)| = {radius}: two solutions, q3 = +-{sols[0][2]:.4g}",
        **common)


def _sqrt_product(a, b):
    """``sqrt(a b)`` of two finite floats ``>= 0``, as ``sqrt(a b)`` where the
    product is a normal float (so the same float as before) and as
    ``sqrt(a) sqrt(b)`` where it would overflow or underflow."""
    product = a * b
    if math.isfinite(product) and (product == 0 and (a == 0 or b == 0) or product >= sys.float_info.min):
        return math.sqrt(product)
    return math.sqrt(a) * math.sqrt(b)


# --------------------------------------------------------------------------- #
# Jacobian and singularities
# --------------------------------------------------------------------------- #
def jacobian(q, L):
    r"""The analytic Jacobian :math:`J(q) = \partial r / \partial q` of eq. (1), shape (4, 4).

    Differentiated symbolically, once, from the task vector of :func:`task_vector`.

    .. math::

        J = \begin{pmatrix}
            q_3 c_1 - L s_1 c_4 & 0 & s_1 & -L c_1 s_4 \\
            q_3 s_1 + L c_1 c_4 & 0 & -c_1 & -L s_1 s_4 \\
            0 & 1 & 0 & L c_4 \\
            0 & 0 & 0 & 1 \end{pmatrix}

    Examples
    --------
    >>> import sympy as sp
    >>> q = sp.symbols("q1:5"); L = sp.Symbol("L", positive=True)
    >>> sp.simplify(jacobian(q, L) - task_vector(q, L).jacobian(sp.Matrix(q))) == sp.zeros(4, 4)
    True
    """
    return _evaluate(_model().J, q, L)


def _det(M):
    """Determinant by Laplace expansion along the first row (numbers or symbols)."""
    n = M.shape[0]
    if n == 1:
        return M[0, 0]
    total = 0
    for j in range(n):
        if M[0, j] == 0:
            continue
        keep = [k for k in range(n) if k != j]
        minor = M[1:, keep]  # numpy and sympy both take a list of columns
        total = total + (-1) ** j * M[0, j] * _det(minor)
    return total


def jacobian_determinant(q, L):
    r"""``det J(q)``, which works out to ``q3``: the robot is singular iff ``q3 = 0``.

    Examples
    --------
    >>> import sympy as sp
    >>> q = sp.symbols("q1:5"); L = sp.Symbol("L", positive=True)
    >>> jacobian_determinant(q, L)
    q3
    >>> round(float(jacobian_determinant([0.3, 1.0, -2.0, 0.5], 1.5)), 12)
    -2.0
    """
    bk, _ = inputs({"q": vector(q, "q", 4), "L": _check_L(L)})
    return bk.simplify(_det(jacobian(q, L)))


# --------------------------------------------------------------------------- #
# workspace
# --------------------------------------------------------------------------- #
def ws1_radius(alpha, L):
    r"""Radius ``L|cos(alpha)|`` of the cylinder about ``z_0`` whose outside is ``WS1(alpha)``.

    ``WS1(alpha)`` is the set of positions reachable with the orientation
    ``alpha`` (``q2, q3`` unlimited): :math:`p_x^2 + p_y^2 \ge L^2\cos^2\alpha`.
    Their union over ``alpha`` (radius 0 at ``alpha = +-pi/2``) is all of
    :math:`\mathbb{R}^3`; their intersection (radius ``L`` at ``alpha = 0``) is the
    outside of the cylinder of radius ``L``.

    Examples
    --------
    >>> ws1_radius(0.0, 1.5), round(float(ws1_radius(np.pi / 3, 1.5)), 12)
    (1.5, 0.75)
    """
    bk, (alpha, L) = inputs({"alpha": alpha, "L": _check_L(L)})
    radius = abs(L * bk.cos(alpha))         # abs: sympy Abs or numpy absolute
    return radius if bk.symbolic else float(radius)


def in_ws1(p, alpha, L, tol: float = DEFAULT_TOL) -> bool:
    """Whether the position ``p`` (3 numbers) is in ``WS1(alpha)``, within ``tol`` [m] (finite, >= 0).

    Examples
    --------
    >>> in_ws1([0, 1.5, 4], 0.0, 1.5), in_ws1([1, 1, 2], 0.0, 1.5)
    (True, False)
    """
    p = _check_point(p)
    radius = ws1_radius(number(alpha, "alpha"), number(_check_L(L), "L"))
    return bool(math.hypot(p[0], p[1]) >= radius - tolerance(tol))


def _check_point(p):
    return inputs({"p": vector(p, "p", 3)}, symbolic=False)[1][0]


def in_secondary_workspace(p, L, tol: float = DEFAULT_TOL) -> bool:
    """Whether ``p`` is in ``WS1(alpha)`` for every ``alpha``: outside radius ``L``, within ``tol``."""
    return in_ws1(p, 0.0, L, tol)


def reachable_alpha(p, L):
    r"""The orientations ``alpha`` in ``(-pi, pi]`` with which ``p`` can be reached.

    :math:`|\cos\alpha| \le \rho / L`, with :math:`\rho = \sqrt{p_x^2+p_y^2}`:
    every ``alpha`` when :math:`\rho \ge L`, otherwise the two arcs
    :math:`\alpha_0 \le |\alpha| \le \pi - \alpha_0` with
    :math:`\alpha_0 = \arccos(\rho / L)`.

    Returns
    -------
    intervals : list of (low, high) pairs [rad]

    Examples
    --------
    >>> [tuple(round(x, 4) for x in iv) for iv in reachable_alpha([1, 1, 2], 1.5)]
    [(-2.8018, -0.3398), (0.3398, 2.8018)]
    """
    p = _check_point(p)
    L = number(_check_L(L), "L")
    rho = math.hypot(p[0], p[1])
    if rho >= L:
        return [(-math.pi, math.pi)]
    a0 = math.acos(rho / L)
    return [(-(math.pi - a0), -a0), (a0, math.pi - a0)]
