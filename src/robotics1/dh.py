r"""Denavit-Hartenberg chains (standard, distal convention).

A DH table is data: one :class:`DHLink` per joint, each revolute or prismatic,
collected in a :class:`DHChain` with an optional base transform (e.g.
:math:`{}^wT_0`) and tool transform (e.g. :math:`{}^nT_e`).

The link transform of row *i* is

.. math::

    {}^{i-1}A_i = R_z(\theta_i)\,T_z(d_i)\,T_x(a_i)\,R_x(\alpha_i) =
    \begin{pmatrix}
    c_{\theta} & -s_{\theta} c_{\alpha} &  s_{\theta} s_{\alpha} & a\,c_{\theta} \\
    s_{\theta} &  c_{\theta} c_{\alpha} & -c_{\theta} s_{\alpha} & a\,s_{\theta} \\
    0 & s_{\alpha} & c_{\alpha} & d \\
    0 & 0 & 0 & 1
    \end{pmatrix},

where the joint variable :math:`q_i` *adds* to the table's constant entry:
:math:`\theta_i + q_i` for a revolute joint, :math:`d_i + q_i` for a
prismatic one. A table entry is therefore the constant offset (0 for most
rows; e.g. :math:`\theta_2 = -\pi/2` for the prismatic joint 2 of the PPR
robot of the exam).

Numbers and symbols from one definition (:mod:`robotics1._backend`): the
result is a ``sympy.Matrix`` when ``q`` holds a sympy object or the table
(or the base/tool transform) holds a free symbol such as a length ``L``;
otherwise it is a float ``numpy`` array, exact constants such as ``sp.pi``
in the table being evaluated to floats. To evaluate a table with a symbolic
length numerically, substitute it first with :meth:`DHChain.subs`.

Examples
--------
>>> import sympy as sp
>>> q1, q2, q3 = joint_symbols(3)
>>> L = sp.Symbol("L", positive=True)
>>> ppr = DHChain([DHLink(-sp.pi/2, 0, 0, 0, "P"),
...                DHLink(-sp.pi/2, 0, 0, -sp.pi/2, "P"),
...                DHLink(0, L, 0, 0, "R")])
>>> ppr.joints
('prismatic', 'prismatic', 'revolute')
>>> ppr.table()
Matrix([
[-pi/2, 0, q1,     0],
[-pi/2, 0, q2, -pi/2],
[    0, L,  0,    q3]])
>>> ppr.fk([q1, q2, q3])[:3, 3].T
Matrix([[0, -L*sin(q3) + q2, L*cos(q3) + q1]])

With the base transform wT0 of the exam's solution, the world position:

>>> wT0 = sp.Matrix([[0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 0], [0, 0, 0, 1]])
>>> ppr_w = DHChain(ppr.links, base=wT0)
>>> ppr_w.fk([q1, q2, q3])[:3, 3].T
Matrix([[-L*sin(q3) + q2, L*cos(q3) + q1, 0]])
>>> ppr_w.subs({L: 1}).fk([0.0, 2.0, 0.0])[:3, 3].round(12) + 0.0
array([2., 1., 0.])
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
import sympy as sp

from ._backend import NUMERIC, SYMBOLIC, inputs, is_symbolic
from .transforms import DEFAULT_TOL, check_transform
from .validation import integer, real, tolerance, vector

__all__ = ["DHLink", "DHChain", "dh_matrix", "joint_symbols", "REVOLUTE", "PRISMATIC"]

REVOLUTE = "revolute"
PRISMATIC = "prismatic"
_JOINT_NAMES = {"revolute": REVOLUTE, "r": REVOLUTE, "prismatic": PRISMATIC, "p": PRISMATIC}


def joint_symbols(n: int, name: str = "q"):
    """The real sympy symbols ``q1, ..., qn`` (a tuple, also for ``n == 1``).

    Examples
    --------
    >>> joint_symbols(3)
    (q1, q2, q3)
    >>> joint_symbols(1, "theta")
    (theta1,)
    """
    n = integer(n, "n", minimum=1)
    return tuple(sp.Symbol(f"{name}{i}", real=True) for i in range(1, n + 1))


def dh_matrix(alpha, a, d, theta):
    r"""The standard DH homogeneous transform :math:`R_z(\theta)T_z(d)T_x(a)R_x(\alpha)`.

    Parameters
    ----------
    alpha, a, d, theta : float or sympy expression
        Twist [rad], link length, link offset, joint angle [rad] (the *total*
        values, joint variable included).

    Returns
    -------
    A : array, shape (4, 4), or sympy.Matrix
        Float ``numpy`` for numbers, ``sympy.Matrix`` as soon as one input is
        a sympy object.

    Examples
    --------
    >>> import sympy as sp
    >>> dh_matrix(sp.pi / 2, 0, sp.Symbol("d"), 0)
    Matrix([
    [1, 0,  0, 0],
    [0, 0, -1, 0],
    [0, 1,  0, d],
    [0, 0,  0, 1]])
    >>> dh_matrix(0.0, 2.0, 0.0, 0.0)[:3, 3]
    array([2., 0., 0.])
    """
    bk, (alpha, a, d, theta) = inputs({"alpha": alpha, "a": a, "d": d, "theta": theta})
    ct, st = bk.cos(theta), bk.sin(theta)
    ca, sa = bk.cos(alpha), bk.sin(alpha)
    return bk.matrix([[ct, -st * ca, st * sa, a * ct],
                      [st, ct * ca, -ct * sa, a * st],
                      [0, sa, ca, d],
                      [0, 0, 0, 1]])


def _has_free_symbols(value) -> bool:
    return isinstance(value, (sp.Basic, sp.MatrixBase)) and bool(value.free_symbols)


def _free_symbols(*values) -> set:
    """The free symbols of sympy scalars/matrices among ``values`` (others ignored)."""
    out = set()
    for v in values:
        if isinstance(v, (sp.Basic, sp.MatrixBase)):
            out |= v.free_symbols
    return out


def _check_rigid(M, name: str, tol: float):
    """Raise unless ``M`` (4x4, float array or sympy.Matrix) is a rigid transform.

    Numbers (and exact sympy constants such as ``sqrt(2)/2``) get the full
    :func:`robotics1.transforms.check_transform` (last row, orthonormal
    rotation block, determinant +1, within ``tol``). With free symbols the
    check stays cheap (no ``simplify`` of long expressions): the last row must
    be exactly ``(0, 0, 0, 1)``, and the rotation block is checked numerically
    when it holds no free symbol (a symbolic translation is fine); a rotation
    block with free symbols is accepted unchecked.
    """
    if isinstance(M, sp.MatrixBase) and M.free_symbols:
        last = list(M[3, :])
        if any(_free_symbols(v) or not v.is_real or abs(float(v - w)) > tol for v, w in zip(last, (0, 0, 0, 1))):
            raise ValueError(f"Expected {name} to be a rigid homogeneous transform with last row "
                             f"(0, 0, 0, 1), got ({', '.join(str(v) for v in last)}).")
        R = M[:3, :3]
        if R.free_symbols:
            return
        M = sp.Matrix.vstack(sp.Matrix.hstack(R, sp.zeros(3, 1)), sp.Matrix([[0, 0, 0, 1]]))
    if isinstance(M, sp.MatrixBase):
        try:
            M = np.array(M.evalf(), dtype=float)
        except (TypeError, ValueError) as err:
            raise ValueError(f"Expected {name} to be a real 4x4 homogeneous transform, got {M.tolist()!r}.") from err
    try:
        check_transform(M, tol=tol)
    except ValueError as err:
        raise ValueError(f"Expected {name} to be a rigid homogeneous transform, got a matrix that is not one: "
                         f"{err}") from err


def _as_transform(T, name: str, tol: float = DEFAULT_TOL):
    """Validate a 4x4 rigid homogeneous transform (see :func:`_check_rigid`);
    keep sympy as sympy."""
    if T is None:
        return None
    if isinstance(T, sp.MatrixBase) or is_symbolic(T):
        M = sp.Matrix(T)
        if M.shape != (4, 4):
            raise ValueError(f"Expected {name} to be a 4x4 homogeneous transform, got shape {M.shape}.")
        if M.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
            raise ValueError(f"Expected {name} to be a finite 4x4 homogeneous transform, got {M.tolist()!r}.")
    else:
        try:
            M = np.asarray(T, dtype=float)
        except (TypeError, ValueError) as err:
            raise ValueError(f"Expected {name} to be a 4x4 homogeneous transform, got {T!r}.") from err
        if M.shape != (4, 4) or not np.all(np.isfinite(M)):
            raise ValueError(f"Expected {name} to be a finite 4x4 homogeneous transform, got shape {M.shape}.")
    _check_rigid(M, name, tol)
    return M


@dataclass(frozen=True)
class DHLink:
    """One row of a standard DH table.

    Parameters
    ----------
    alpha, a, d, theta : float or sympy expression
        The table's constant entries. The joint variable adds to ``theta``
        (revolute) or to ``d`` (prismatic), so for the joint's own column the
        entry is the constant offset (usually 0).
    joint : {"revolute", "prismatic", "R", "P"}
        Joint type (case-insensitive); stored as "revolute" / "prismatic".

    Examples
    --------
    >>> DHLink(0, 1, 0, 0, "R").joint
    'revolute'
    >>> DHLink(0, 1, 0, 0, "screw")
    Traceback (most recent call last):
    ...
    ValueError: Expected joint to be 'revolute'/'R' or 'prismatic'/'P', got 'screw'.
    """

    alpha: object
    a: object
    d: object
    theta: object
    joint: str = REVOLUTE

    def __post_init__(self):
        key = self.joint.lower() if isinstance(self.joint, str) else None
        if key not in _JOINT_NAMES:
            raise ValueError(
                f"Expected joint to be 'revolute'/'R' or 'prismatic'/'P', got {self.joint!r}.")
        object.__setattr__(self, "joint", _JOINT_NAMES[key])
        for name in ("alpha", "a", "d", "theta"):
            object.__setattr__(self, name, real(getattr(self, name), name))
        # float copies of the entries, evaluated once (sympy's evalf is slow in loops)
        free = any(_has_free_symbols(v) for v in (self.alpha, self.a, self.d, self.theta))
        object.__setattr__(self, "_free", free)
        floats = None if free else tuple(float(v) for v in (self.alpha, self.a, self.d, self.theta))
        object.__setattr__(self, "_floats", floats)

    @property
    def is_revolute(self) -> bool:
        return self.joint == REVOLUTE

    @property
    def has_free_symbols(self) -> bool:
        return self._free

    def parameters(self, q=0):
        """The total ``(alpha, a, d, theta)`` at joint value ``q`` (added to
        ``theta`` or ``d``)."""
        if self.is_revolute:
            return self.alpha, self.a, self.d, self.theta + q
        return self.alpha, self.a, self.d + q, self.theta

    def exact_parameters(self, q=0):
        """:meth:`parameters` with every entry a sympy object (integers exact)."""
        _, (alpha, a, d, theta, q) = inputs({"alpha": self.alpha, "a": self.a, "d": self.d,
                                              "theta": self.theta, "q": q}, symbolic=True)
        return DHLink(alpha, a, d, theta, joint=self.joint).parameters(q)

    def transform(self, q, symbolic: bool | None = None):
        """The link transform :math:`{}^{i-1}A_i(q)`.

        ``symbolic=None`` decides from the inputs (sympy ``q`` or a free
        symbol in the row); True/False forces the arithmetic.
        """
        q = real(q, "q")
        if symbolic is None:
            symbolic = is_symbolic(q) or self.has_free_symbols
        if symbolic:
            return dh_matrix(*self.exact_parameters(q))
        if self.has_free_symbols:
            raise ValueError(
                f"Expected numeric link parameters for a numeric transform, got {self!r}; "
                "substitute the symbols first (DHChain.subs).")
        alpha, a, d, theta = self._floats
        q = float(q)
        return dh_matrix(alpha, a, d + q, theta) if self.joint == PRISMATIC else dh_matrix(alpha, a, d, theta + q)

    def subs(self, mapping) -> "DHLink":
        """A copy with sympy substitutions applied to the entries."""
        vals = [v.subs(mapping) if isinstance(v, sp.Basic) else v
                for v in (self.alpha, self.a, self.d, self.theta)]
        return DHLink(*vals, joint=self.joint)


class DHChain:
    """A serial chain of DH links with optional base and tool transforms.

    Parameters
    ----------
    links : sequence of DHLink or of ``(alpha, a, d, theta, joint)`` tuples
    base : array_like (4, 4) or sympy.Matrix, optional
        Pose of :math:`RF_0` in the world frame, :math:`{}^wT_0` (identity
        when omitted).
    tool : array_like (4, 4) or sympy.Matrix, optional
        Pose of the end-effector frame in the last DH frame, :math:`{}^nT_e`
        (identity when omitted).
    tol : float, optional
        Largest accepted deviation of ``base``/``tool`` from a rigid transform
        (orthonormal rotation block with determinant +1, last row
        ``(0, 0, 0, 1)``); default 1e-9 (``transforms.DEFAULT_TOL``: accepts
        any transform computed in floats, rejects e.g. a scaling). With free
        symbols in a rotation block only its shape and the last row are
        checked (an exact symbolic check may be slow).

    Notes
    -----
    Frames are numbered as in the course: :math:`RF_0` (base of the DH chain),
    :math:`RF_1, \\dots, RF_n`, and :math:`RF_e` (tool). :meth:`transforms`
    returns all of them in the world frame.
    """

    def __init__(self, links: Sequence, base=None, tool=None, tol: float = DEFAULT_TOL):
        links = list(links)
        if not links:
            raise ValueError("Expected at least one DH link, got an empty table.")
        parsed = []
        for i, link in enumerate(links, start=1):
            if isinstance(link, DHLink):
                parsed.append(link)
            elif isinstance(link, (tuple, list)) and len(link) == 5:
                parsed.append(DHLink(*link))
            else:
                raise ValueError(
                    f"Expected link {i} to be a DHLink or an (alpha, a, d, theta, joint) tuple, got {link!r}.")
        self.links = tuple(parsed)
        self.tol = tol = tolerance(tol, "tol")
        self.base = _as_transform(base, "base", tol)
        self.tool = _as_transform(tool, "tool", tol)
        self._free = (any(link.has_free_symbols for link in self.links)
                      or _has_free_symbols(self.base) or _has_free_symbols(self.tool))
        self._base_f = None if self._free else self._convert(self.base, False)
        self._tool_f = None if self._free else self._convert(self.tool, False)

    # ----------------------------------------------------------------- info
    @property
    def n(self) -> int:
        """Number of joints."""
        return len(self.links)

    @property
    def joints(self) -> tuple:
        """Joint types, e.g. ``('prismatic', 'prismatic', 'revolute')``."""
        return tuple(link.joint for link in self.links)

    @property
    def has_free_symbols(self) -> bool:
        return self._free

    def __repr__(self) -> str:
        kinds = "".join("R" if j == REVOLUTE else "P" for j in self.joints)
        return f"DHChain({kinds}, n={self.n})"

    def table(self, q=None):
        """The DH table as an ``n x 4`` sympy Matrix with columns
        ``(alpha_i, a_i, d_i, theta_i)``, the joint variables (default
        symbols ``q1..qn``) placed in their column."""
        q = joint_symbols(self.n) if q is None else self._check_q(q)
        rows = []
        for link, qi in zip(self.links, q):
            rows.append(list(link.exact_parameters(qi)))
        return sp.Matrix(rows)

    def to_markdown(self, q=None) -> str:
        """The table as a Markdown table with LaTeX entries (for display)."""
        T = self.table(q)
        lines = [r"| $i$ | $\alpha_i$ | $a_i$ | $d_i$ | $\theta_i$ |", "|---|---|---|---|---|"]
        for i in range(self.n):
            cells = " | ".join(f"${sp.latex(T[i, j])}$" for j in range(4))
            lines.append(f"| {i + 1} | {cells} |")
        return "\n".join(lines)

    def subs(self, mapping) -> "DHChain":
        """A copy with sympy substitutions in the table, base and tool."""
        def sub_T(T):
            return T.subs(mapping) if isinstance(T, sp.MatrixBase) else T
        return DHChain([link.subs(mapping) for link in self.links],
                       base=sub_T(self.base), tool=sub_T(self.tool), tol=self.tol)

    # ----------------------------------------------------------- kinematics
    def _check_q(self, q):
        return vector(q, "q", self.n)

    def _symbolic(self, q) -> bool:
        return is_symbolic(q) or self.has_free_symbols

    def _convert(self, T, symbolic: bool):
        if T is None:
            return None
        # T comes from _as_transform: a sympy Matrix or a float array
        return sp.Matrix(T) if symbolic else np.asarray(T, dtype=float)

    def link_transform(self, i: int, q_i):
        """:math:`{}^{i-1}A_i(q_i)` for the 1-based link index ``i``."""
        if not isinstance(i, (int, np.integer)) or isinstance(i, bool) or not 1 <= i <= self.n:
            raise ValueError(f"Expected a link index i in 1..{self.n}, got {i!r}.")
        # a free symbol in the base/tool makes the chain symbolic; otherwise the link decides from q_i
        return self.links[i - 1].transform(q_i, symbolic=self.has_free_symbols or None)

    def transforms(self, q, simplify: bool = False):
        """Poses in the world frame of every frame, for drawing.

        Returns
        -------
        list of n + 2 transforms
            ``[wT0, wT1, ..., wTn, wTe]`` (``wT0`` is the base transform;
            ``wTe = wTn @ nTe``). Float arrays, or sympy Matrices when
            symbolic (``simplify=True`` trig-simplifies each entry).
        """
        q = self._check_q(q)
        symbolic = self._symbolic(q)
        bk = SYMBOLIC if symbolic else NUMERIC
        base = self._convert(self.base, True) if symbolic else self._base_f
        tool = self._convert(self.tool, True) if symbolic else self._tool_f
        T = bk.eye(4) if base is None else base
        poses = [T]
        for link, qi in zip(self.links, q):
            T = T @ link.transform(qi, symbolic=symbolic)
            if symbolic and simplify:
                T = T.applyfunc(sp.trigsimp)
            poses.append(T)
        poses.append(T if tool is None else T @ tool)
        if symbolic and simplify:
            poses[-1] = poses[-1].applyfunc(sp.trigsimp)
        return poses

    def fk(self, q, simplify: bool = False):
        """Direct kinematics :math:`{}^wT_e(q) = {}^wT_0\\,A_1(q_1)\\cdots A_n(q_n)\\,{}^nT_e`.

        Returns
        -------
        T : array, shape (4, 4), or sympy.Matrix
        """
        return self.transforms(q, simplify=simplify)[-1]

    def origins(self, q):
        """Origins of ``RF_0, RF_1, ..., RF_n, RF_e`` in the world frame:
        float array of shape (n + 2, 3) (numeric ``q`` and table only).

        Raises
        ------
        ValueError
            When ``q``, the table, the base or the tool holds a free symbol
            (substitute it first, :meth:`subs`).

        Examples
        --------
        >>> import sympy as sp
        >>> chain = DHChain([(0, sp.Symbol("L"), 0, 0, "R")])
        >>> chain.subs({sp.Symbol("L"): 2}).origins([0.0])[-1]
        array([2., 0., 0.])
        >>> chain.origins([0.0])
        Traceback (most recent call last):
        ...
        ValueError: Expected numeric joint values and a numeric table for origins(), got free symbols L; substitute them first (DHChain.subs).
        """
        q = self._check_q(q)
        free = _free_symbols(*q, self.base, self.tool,
                             *(v for link in self.links for v in (link.alpha, link.a, link.d, link.theta)))
        if free:
            names = ", ".join(sorted(str(s) for s in free))
            raise ValueError(f"Expected numeric joint values and a numeric table for origins(), got free symbols "
                             f"{names}; substitute them first (DHChain.subs).")
        poses = self.transforms(q)
        return np.array([np.asarray(np.array(T, dtype=float))[:3, 3] for T in poses])
