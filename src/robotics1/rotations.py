"""Rotations: elementary rotations, Euler and RPY angles, axis-angle, checks.

Convention: a rotation matrix ``R_ab`` maps coordinates in frame b to
coordinates in frame a (its columns are b's unit axes expressed in a).
Angles are in radians.

* :func:`rot_x`, :func:`rot_y`, :func:`rot_z`, :func:`rot_axis`, :func:`skew`:
  the elementary blocks.
* :func:`rotation_from_euler` / :func:`euler_from_rotation`: the twelve
  three-angle sequences about **moving** axes (Euler angles) or **fixed**
  axes (RPY angles), 24 conventions in all; the inverse names the regular
  case (two solutions) and the singular case (only the sum or the
  difference of the two outer angles is fixed).
* :func:`rotation_from_axis_angle` / :func:`axis_angle_from_rotation`:
  Rodrigues' formula and its inverse, with the cases ``theta = 0`` (axis
  undefined) and ``theta = pi`` (two opposite axes).
* :func:`check_rotation`: ``ValueError`` for anything that is not a rotation.

The direct maps work on floats (float ``numpy`` array out) and on sympy
symbols (``sympy.Matrix`` out) from one definition. The inverse maps solve
numbers (a sympy matrix without free symbols is evaluated to floats).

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

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import sympy as sp

from ._backend import inputs
from .results import InverseSolution, format_values
from .validation import choice, matrix, real, tolerance, vector

__all__ = [
    "rot_x",
    "rot_y",
    "rot_z",
    "rot_axis",
    "skew",
    "SEQUENCES",
    "scipy_sequence",
    "rotation_from_euler",
    "euler_from_rotation",
    "euler_relabeling",
    "EulerSolution",
    "rotation_from_axis_angle",
    "axis_angle_from_rotation",
    "AxisAngleSolution",
    "check_rotation",
]

# ----------------------------------------------------------------------------
# Tolerances (named, with the reason for their default)
# ----------------------------------------------------------------------------

# Orthonormality check: products of a few float rotations stay orthonormal to
# ~1e-15; 1e-9 accepts any matrix computed in floats (or typed with 9+
# significant digits) and rejects a genuinely wrong one. A matrix copied from
# a text at 4 decimals needs an explicit ``check_tol`` of about 1e-3.
CHECK_TOL = 1e-9

# Singularity of the inverse maps (sigma = |sin| or |cos| of the middle angle,
# |sin theta| for axis-angle). A matrix built in floats from exactly singular
# data has sigma ~ 1e-16; 1e-10 leaves six orders of magnitude of margin, and
# a middle angle 1e-9 away from singular is still solved as regular, to full
# precision (the well-conditioned sum or difference of the outer angles is
# read from the matrix entries that do not vanish at the singularity).
SINGULAR_TOL = 1e-10


# ----------------------------------------------------------------------------
# Elementary rotations
# ----------------------------------------------------------------------------

def rot_x(angle):
    r"""Elementary rotation about x by ``angle`` [rad].

    .. math:: R_x(\theta) = \begin{pmatrix} 1 & 0 & 0 \\ 0 & c & -s \\ 0 & s & c \end{pmatrix}

    Returns
    -------
    R : array, shape (3, 3) or sympy.Matrix
    """
    bk, (angle,) = inputs({"angle": angle})
    c, s = bk.cos(angle), bk.sin(angle)
    return bk.matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(angle):
    r"""Elementary rotation about y by ``angle`` [rad].

    .. math:: R_y(\theta) = \begin{pmatrix} c & 0 & s \\ 0 & 1 & 0 \\ -s & 0 & c \end{pmatrix}

    Returns
    -------
    R : array, shape (3, 3) or sympy.Matrix
    """
    bk, (angle,) = inputs({"angle": angle})
    c, s = bk.cos(angle), bk.sin(angle)
    return bk.matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(angle):
    r"""Elementary rotation about z by ``angle`` [rad].

    .. math:: R_z(\theta) = \begin{pmatrix} c & -s & 0 \\ s & c & 0 \\ 0 & 0 & 1 \end{pmatrix}

    Returns
    -------
    R : array, shape (3, 3) or sympy.Matrix
    """
    bk, (angle,) = inputs({"angle": angle})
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
    return _ELEMENTARY[choice(axis, "axis", tuple(_ELEMENTARY))](angle)


def skew(v):
    r"""Skew-symmetric matrix ``S(v)`` with ``S(v) @ w == cross(v, w)``.

    .. math:: S(v) = \begin{pmatrix} 0 & -v_z & v_y \\ v_z & 0 & -v_x \\ -v_y & v_x & 0 \end{pmatrix}

    Parameters
    ----------
    v : list, tuple, array of 3 entries (shape (3,), (3, 1) or (1, 3)), or sympy.Matrix
        Real numbers or sympy expressions.

    Examples
    --------
    >>> skew([1, 2, 3])
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    >>> skew(3.0)
    Traceback (most recent call last):
    ...
    ValueError: Expected v to hold 3 real numbers, got 3.0.
    """
    bk, ((x, y, z),) = inputs({"v": vector(v, "v", 3)})
    return bk.matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])


# ----------------------------------------------------------------------------
# Input checks
# ----------------------------------------------------------------------------

#: The twelve valid three-axis sequences (no two consecutive axes equal):
#: six proper Euler (first axis = last axis) and six Tait-Bryan (all different).
SEQUENCES = tuple(a + b + c for a in "XYZ" for b in "XYZ" for c in "XYZ" if a != b and b != c)

_AXES_WORDS = ("moving", "fixed")


def _parse_sequence(sequence) -> str:
    """The sequence in upper case, or ``ValueError`` saying what was expected."""
    what = ("3 letters from x, y, z with no two consecutive equal "
            f"(one of {', '.join(SEQUENCES)}; case does not matter)")
    return choice(sequence, "sequence", SEQUENCES, what=what)


def _parse_axes(axes) -> str:
    what = "'moving' (Euler angles, about the current axes) or 'fixed' (RPY angles, about the axes of the initial frame)"
    return choice(axes, "axes", _AXES_WORDS, what=what)


def scipy_sequence(sequence, axes="moving") -> str:
    """The equivalent sequence string of ``scipy.spatial.transform.Rotation``.

    scipy tells moving (intrinsic) from fixed (extrinsic) axes by letter case:
    upper case for moving axes, lower case for fixed axes. Its angles are
    given in the same order as here (the order in which the rotations are
    performed), so ``Rotation.from_euler(scipy_sequence(s, axes), angles)``
    is ``rotation_from_euler(s, angles, axes)``.

    Examples
    --------
    >>> scipy_sequence("zxy"), scipy_sequence("YXY", axes="fixed")
    ('ZXY', 'yxy')
    """
    seq = _parse_sequence(sequence)
    return seq if _parse_axes(axes) == "moving" else seq.lower()


def _numeric_matrix(R, name: str = "R") -> np.ndarray:
    """``R`` as a float array of shape (3, 3), or ``ValueError``."""
    _, (rows,) = inputs({name: matrix(R, name, (3, 3))}, symbolic=False)
    return np.array(rows, dtype=float)


def _vanishes(value, tol: float) -> bool:
    """A simplified sympy entry is zero: exactly when it has free symbols,
    within ``tol`` when it is a constant (float rounding of numeric entries)."""
    if value.free_symbols:
        return False  # an expression with free symbols is not the literal 0
    try:
        number = complex(sp.N(value, 30))
    except TypeError:  # zoo, or a value sympy cannot evaluate
        return False
    return abs(number.imag) <= tol and abs(number.real) <= tol


def check_rotation(R, tol: float = CHECK_TOL):
    r"""Check that ``R`` is a rotation matrix and return it.

    A rotation matrix is real, 3x3, orthonormal (:math:`R^T R = I`) and has
    :math:`\det R = +1`.

    Parameters
    ----------
    R : array_like, shape (3, 3), or sympy.Matrix
    tol : float
        Largest accepted entry of :math:`|R^T R - I|` and of
        :math:`|\det R - 1|` for numbers (default ``CHECK_TOL = 1e-9``: any
        matrix computed in floats passes; a matrix typed at 4 decimals needs
        ``tol=1e-3``); a finite real number >= 0. A sympy matrix with free
        symbols is checked exactly (``sympy.simplify``); an entry of
        :math:`R^T R - I` (or :math:`\det R - 1`) that simplifies to a
        constant, e.g. from float entries, is compared with ``tol``.

    Returns
    -------
    R : float array, shape (3, 3), or the sympy.Matrix when it has free symbols

    Raises
    ------
    ValueError
        Wrong shape, non-real or non-finite entries, not orthonormal within
        ``tol``, or a reflection (``det R = -1``); ``tol`` not a finite real
        number >= 0.

    Examples
    --------
    >>> check_rotation(rot_z(0.3)).shape
    (3, 3)
    >>> check_rotation(np.diag([1.0, 1.0, -1.0]))
    Traceback (most recent call last):
    ...
    ValueError: Expected det R = +1 (a rotation), got det R = -1 (a reflection).
    >>> check_rotation(np.eye(2))
    Traceback (most recent call last):
    ...
    ValueError: Expected R to be a 3x3 matrix, got shape (2, 2).
    """
    tol = tolerance(tol, "tol")
    if isinstance(R, sp.MatrixBase) and R.free_symbols:
        matrix(R, "R", (3, 3))
        if not all(_vanishes(v, tol) for v in sp.simplify(R.T * R - sp.eye(3))):
            raise ValueError("Expected R^T R = I (orthonormal), got a matrix for which sympy cannot show it.")
        if not _vanishes(sp.simplify(R.det() - 1), tol):
            raise ValueError("Expected det R = +1 (a rotation), got a matrix for which sympy cannot show it.")
        return R
    A = _numeric_matrix(R)
    det = float(np.linalg.det(A))
    if abs(det + 1) <= 0.5:  # det in [-1.5, -0.5]: a reflection, perhaps rounded
        raise ValueError(f"Expected det R = +1 (a rotation), got det R = {det:.6g} (a reflection).")
    err = float(np.max(np.abs(A.T @ A - np.eye(3))))
    if err > tol:
        raise ValueError(
            f"Expected R to be orthonormal (max |R^T R - I| <= {tol:g}), got max |R^T R - I| = {err:.3g}."
        )
    if abs(det - 1) > tol:
        raise ValueError(f"Expected det R = +1 (a rotation), got det R = {det:.6g}.")
    return A


# ----------------------------------------------------------------------------
# Euler (moving axes) and RPY (fixed axes) angles
# ----------------------------------------------------------------------------

def rotation_from_euler(sequence, angles, axes="moving"):
    r"""Rotation matrix of a three-angle sequence about moving or fixed axes.

    Parameters
    ----------
    sequence : str
        Three letters from x, y, z, no two consecutive equal, any case: one
        of the twelve ``SEQUENCES`` (``"XYX"``, ``"XYZ"``, ..., ``"ZYZ"``).
    angles : sequence of 3 numbers or sympy expressions [rad]
        The angles in the order in which the rotations are performed.
    axes : {"moving", "fixed"}
        ``"moving"``: Euler angles, each rotation about an axis of the current
        (rotated) frame; ``"ZXY"`` with :math:`(\alpha, \beta, \gamma)` is

        .. math:: R = R_z(\alpha)\,R_x(\beta)\,R_y(\gamma).

        ``"fixed"``: RPY angles, each rotation about an axis of the initial
        (fixed) frame; ``"YXY"`` with :math:`(\phi, \chi, \psi)` is

        .. math:: R = R_y(\psi)\,R_x(\chi)\,R_y(\phi).

        The fixed sequence abc with angles (p, q, r) equals the moving
        sequence cba with angles (r, q, p).

    Returns
    -------
    R : float array, shape (3, 3), or sympy.Matrix (when an angle is symbolic)

    Notes
    -----
    scipy equivalent: ``Rotation.from_euler(s, angles).as_matrix()`` with
    ``s`` the sequence in upper case for moving axes (intrinsic) and lower
    case for fixed axes (extrinsic), see :func:`scipy_sequence`. scipy takes
    the angles in the same order as here, the order in which the rotations
    are performed (for ``"yxy"``: ``[phi, chi, psi]``).

    Examples
    --------
    >>> import sympy as sp
    >>> a, b, c = sp.symbols("alpha beta gamma")
    >>> rotation_from_euler("ZXY", (a, b, c))[2, :]
    Matrix([[-sin(gamma)*cos(beta), sin(beta), cos(beta)*cos(gamma)]])
    >>> R = rotation_from_euler("zxy", (np.pi / 2, np.pi / 4, -np.pi / 4))
    >>> np.round(R, 4) + 0.0
    array([[ 0.5   , -0.7071,  0.5   ],
           [ 0.7071,  0.    , -0.7071],
           [ 0.5   ,  0.7071,  0.5   ]])
    >>> np.allclose(rotation_from_euler("XYZ", (0.1, 0.2, 0.3), axes="fixed"),
    ...             rotation_from_euler("ZYX", (0.3, 0.2, 0.1)))
    True
    """
    seq = _parse_sequence(sequence)
    order = _parse_axes(axes)
    _, (values,) = inputs({"angles": vector(angles, "angles", 3)})
    mats = [rot_axis(axis, value) for axis, value in zip(seq, values)]
    if order == "fixed":  # each new rotation premultiplies
        mats = mats[::-1]
    return mats[0] @ mats[1] @ mats[2]


def _wrap(angle: float) -> float:
    """``angle`` wrapped to [-pi, pi] (atan2's range)."""
    return math.atan2(math.sin(angle), math.cos(angle))


def _parity(i: int, j: int, k: int) -> int:
    return 1 if (i, j, k) in ((0, 1, 2), (1, 2, 0), (2, 0, 1)) else -1


def euler_relabeling(sequence, axes="moving") -> dict:
    """How :func:`euler_from_rotation` solves ``sequence`` about ``axes``: the table it reads.

    A fixed-axes sequence is solved as the reversed moving one (``reverse``: the angles
    reversed after). The moving sequence ``ijk`` is relabelled to the canonical XYX (proper
    Euler, ``proper``) or XYZ (Tait-Bryan) by the permutation ``perm = (i, j, k)`` of parity
    ``eps`` (the angles of the canonical sequence are ``eps`` times the sequence's), and at
    its singularity the middle angle is ``middle["sum"]`` or ``middle["difference"]``, by the
    combination of the outer angles the matrix fixes. The live widgets' JavaScript reads the
    same table (:mod:`robotics1.jsgen`).

    Examples
    --------
    >>> t = euler_relabeling("ZYX")
    >>> t["perm"], t["eps"], t["proper"], t["middle"]["sum"]
    ((2, 1, 0), -1, False, -1.5707963267948966)
    >>> euler_relabeling("yxy", "fixed")["moving"]
    'YXY'
    """
    seq = _parse_sequence(sequence)
    reverse = _parse_axes(axes) == "fixed"
    moving = seq[::-1] if reverse else seq
    idx = ["XYZ".index(ch) for ch in moving]
    proper = idx[0] == idx[2]
    i, j = idx[0], idx[1]
    k = 3 - i - j  # the third axis: the one not in (i, j); idx[2] for Tait-Bryan
    eps = _parity(i, j, k)
    # R_j(pi) = R_j(-pi): a proper sequence reports pi for either parity
    middle = ({"sum": 0.0, "difference": math.pi} if proper
              else {"sum": eps * math.pi / 2, "difference": -eps * math.pi / 2})
    return {"moving": moving, "reverse": reverse, "perm": (i, j, k), "eps": eps, "proper": proper,
            "middle": middle}


@dataclass(frozen=True, kw_only=True)
class EulerSolution(InverseSolution):
    """The solution of the inverse problem for one angle sequence, in the
    vocabulary of :class:`robotics1.results.InverseSolution`.

    Attributes
    ----------
    kind : {"regular", "singular"}
        (A rotation always has angles: never ``"none"``.)
    solutions : tuple of (float, float, float)
        Regular: the two triples, in the order of the given angles, the
        first one with the + sign of the square root (the middle angle with
        positive sine, proper Euler, or positive cosine, Tait-Bryan). Each
        angle in [-pi, pi]. Singular: empty (there are infinitely many).
    free : tuple of str
        Singular: ``("first",)``, the first angle; :meth:`family` gives the
        triple for a value of it.
    fixed : tuple of (str, float)
        Singular: ``("middle", b)`` (0 or pi for proper Euler, +-pi/2 for
        Tait-Bryan) and ``("first + third", value)`` or
        ``("first - third", value)``, the combination of the outer angles
        that the matrix fixes, in [-pi, pi].
    measure : float
        The regularity measure sigma: :math:`|\\sin|` of the middle angle for
        a proper Euler sequence (first axis = last axis), :math:`|\\cos|` of
        the middle angle for a Tait-Bryan sequence (three different axes),
        computed from the matrix entries. Regular when ``measure > tol``.
    sequence : str
        The sequence, upper case (e.g. ``"YXY"``).
    axes : {"moving", "fixed"}
    """

    KINDS: ClassVar[tuple] = ("regular", "singular")

    sequence: str
    axes: str

    @property
    def middle(self):
        """The middle angle in the singular case (None when regular)."""
        return self.value_of("middle") if self.is_singular else None

    @property
    def combination(self):
        """Which combination is fixed in the singular case: ``"sum"``
        (``first + third``) or ``"difference"`` (``first - third``); None
        when regular."""
        if not self.is_singular:
            return None
        return "sum" if "first + third" in dict(self.fixed) else "difference"

    @property
    def value(self):
        """The value of the fixed combination in the singular case (None when regular)."""
        if not self.is_singular:
            return None
        return self.value_of("first + third" if self.combination == "sum" else "first - third")

    def family(self, t):
        """Singular case: the member of the family whose first angle is ``t``.

        Returns ``(t, middle, third)`` with ``third = value - t`` (sum fixed)
        or ``third = t - value`` (difference fixed); ``t`` may be a sympy
        symbol, giving the family symbolically.
        """
        t = self.free_value(t)
        third = self.value - t if self.combination == "sum" else t - self.value
        if not isinstance(t, sp.Basic):
            third = _wrap(third)
            t = float(t)
        return (t, self.middle, third)

    #: The text of :meth:`describe` by kind (``str.format`` templates of text fields; the live
    #: widgets fill the same templates, :mod:`robotics1.jsgen`).
    TEXTS: ClassVar[dict] = {
        "regular": "{sequence} ({axes} axes): regular, sigma = {sigma}, two solutions {solutions} rad",
        "singular": ("{sequence} ({axes} axes): singular (sigma = {sigma_e} <= {tol}), middle angle = {middle}, "
                     "only first {sign} third = {value} is fixed"),
    }

    def describe(self, decimals: int = 4) -> str:
        """One line of text naming the case and its solutions (:attr:`TEXTS`)."""
        f = f"{{:.{decimals}f}}"
        if self.kind == "regular":
            return self.TEXTS["regular"].format(
                sequence=self.sequence, axes=self.axes, sigma=f.format(self.measure),
                solutions="  and  ".join(format_values(s, decimals) for s in self.solutions))
        return self.TEXTS["singular"].format(
            sequence=self.sequence, axes=self.axes, sigma_e=f"{self.measure:.1e}", tol=f"{self.tol:g}",
            middle=f.format(self.middle + 0.0), sign="+" if self.combination == "sum" else "-",
            value=f.format(self.value + 0.0))


def _solve_moving(A: np.ndarray, seq: str, tol: float):
    """Inverse of a moving-axes sequence: (kind, sigma, solutions, middle, fixed, value).

    The sequence (i, j, k) is relabelled to x, y, z by the permutation P with
    columns e_i, e_j, e_k (:func:`euler_relabeling`): P^T R_{e_i}(a) P = R_x(eps a)
    with eps = det P, so M = P^T R P is the canonical XYX (proper Euler) or XYZ
    (Tait-Bryan) matrix of the angles eps (a, b, c).
    """
    table = euler_relabeling(seq)
    proper, eps, perm = table["proper"], table["eps"], list(table["perm"])
    M = A[np.ix_(perm, perm)]
    if proper:
        # R_x(a) R_y(b) R_x(c): M00 = cb, M01 = sb sc, M02 = sb cc, M10 = sa sb, M20 = -ca sb
        sigma = math.hypot(M[0, 1], M[0, 2])
        cb = M[0, 0]
        use_sum = cb >= 0  # (1 + cb) sin/cos(a + c) vs (1 - cb) sin/cos(a - c)
        S = math.atan2(M[2, 1] - M[1, 2], M[1, 1] + M[2, 2])
        D = math.atan2(M[1, 2] + M[2, 1], M[1, 1] - M[2, 2])
    else:
        # R_x(a) R_y(b) R_z(c): M02 = sb, M00 = cb cc, M01 = -cb sc, M12 = -sa cb, M22 = ca cb
        sigma = math.hypot(M[0, 0], M[0, 1])
        sb = M[0, 2]
        use_sum = sb >= 0  # (1 + sb) sin/cos(a + c) vs (1 - sb) sin/cos(a - c)
        S = math.atan2(M[2, 1] + M[1, 0], M[1, 1] - M[2, 0])
        D = math.atan2(M[2, 1] - M[1, 0], M[1, 1] + M[2, 0])
    if sigma > tol:
        sols = []
        for s in (1.0, -1.0):
            if proper:
                b = math.atan2(s * sigma, M[0, 0])
                a = math.atan2(s * M[1, 0], -s * M[2, 0])
                c = math.atan2(s * M[0, 1], s * M[0, 2])
            else:
                b = math.atan2(M[0, 2], s * sigma)
                a = math.atan2(-s * M[1, 2], s * M[2, 2])
                c = math.atan2(-s * M[0, 1], s * M[0, 0])
            # a and c alone lose precision when sigma is small; the combination
            # that the matrix fixes at the nearby singularity is read exactly.
            if use_sum:
                d = _wrap(S - (a + c)) / 2
                a, c = a + d, c + d
            else:
                d = _wrap(D - (a - c)) / 2
                a, c = a + d, c - d
            sols.append((eps * _wrap(a), eps * b, eps * _wrap(c)))
        if proper and eps < 0:  # the + square root is the one with sin(b) > 0
            sols.reverse()
        return "regular", sigma, tuple(sols), None, None, None
    fixed = "sum" if use_sum else "difference"
    middle = table["middle"][fixed]
    value = eps * (S if use_sum else D)
    return "singular", sigma, (), middle, fixed, value


def euler_from_rotation(R, sequence, axes="moving", tol: float = SINGULAR_TOL,
                        check_tol: float = CHECK_TOL) -> EulerSolution:
    r"""Euler (moving axes) or RPY (fixed axes) angles of a rotation matrix.

    Solves ``rotation_from_euler(sequence, angles, axes) = R`` for the angles.

    Parameters
    ----------
    R : array_like, shape (3, 3), or sympy.Matrix without free symbols
        A rotation matrix (checked by :func:`check_rotation` with ``check_tol``).
    sequence : str
        One of the twelve ``SEQUENCES``, any case.
    axes : {"moving", "fixed"}
        As in :func:`rotation_from_euler`; the angles come back in the order
        in which the rotations are performed.
    tol : float
        The case is singular when ``measure <= tol`` (sigma) (default
        ``SINGULAR_TOL = 1e-10``); a finite real number >= 0. In the singular
        case any member of the family reproduces ``R`` to within about ``sigma``.
    check_tol : float
        Tolerance of the rotation check (default ``CHECK_TOL = 1e-9``), a
        finite real number >= 0.

    Returns
    -------
    EulerSolution
        ``kind == "regular"``: ``solutions`` holds the two triples, the one
        with the + square root first. ``kind == "singular"``: the middle
        angle, and which of ``first + third`` / ``first - third`` is fixed
        and its value; ``family(t)`` gives every solution.

    Notes
    -----
    Proper Euler sequence :math:`iji` about moving axes, :math:`R =
    R_i(a) R_j(b) R_i(c)`, with :math:`k` the third axis and
    :math:`\epsilon = \pm 1` the parity of :math:`(i, j, k)`:

    .. math::
        \sigma = \sqrt{R_{ij}^2 + R_{ik}^2} = |\sin b|,\quad
        b = \mathrm{atan2}(\pm\sigma, R_{ii}),\quad
        a = \mathrm{atan2}(\pm R_{ji}, \mp\epsilon R_{ki}),\quad
        c = \mathrm{atan2}(\pm R_{ij}, \pm\epsilon R_{ik}).

    Tait-Bryan sequence :math:`ijk`, :math:`R = R_i(a) R_j(b) R_k(c)`:

    .. math::
        \sigma = \sqrt{R_{ii}^2 + R_{ij}^2} = |\cos b|,\quad
        b = \mathrm{atan2}(\epsilon R_{ik}, \pm\sigma),\quad
        a = \mathrm{atan2}(\mp\epsilon R_{jk}, \pm R_{kk}),\quad
        c = \mathrm{atan2}(\mp\epsilon R_{ij}, \pm R_{ii}).

    A fixed-axes sequence abc with angles (p, q, r) is the moving sequence
    cba with angles (r, q, p). At the singularity (:math:`\sigma = 0`) the two
    outer rotations are about the same line and only the sum or the
    difference of their angles is fixed.

    scipy equivalent: ``Rotation.from_matrix(R).as_euler(s)`` with ``s``
    upper case for moving axes, lower case for fixed axes
    (:func:`scipy_sequence`), angles in the same order as here; scipy returns
    one of the two regular solutions and, at a singularity, warns and sets
    the third angle to zero.

    Examples
    --------
    The exam's relative rotation, as RPY angles about the fixed axes YXY:

    >>> R_if = rotation_from_euler("YXY", (0.3791, -1.3668, -0.4769), axes="fixed")
    >>> sol = euler_from_rotation(R_if, "YXY", axes="fixed")
    >>> sol.kind, round(sol.measure, 4)
    ('regular', 0.9793)
    >>> [tuple(round(v, 4) for v in s) for s in sol.solutions]
    [(-2.7625, 1.3668, 2.6647), (0.3791, -1.3668, -0.4769)]

    A singular case: the middle angle of ZXZ is zero, only the sum is fixed:

    >>> sol = euler_from_rotation(rot_z(0.7), "ZXZ")
    >>> sol.kind, sol.free, sol.fixed
    ('singular', ('first',), (('middle', 0.0), ('first + third', 0.7)))
    >>> np.allclose(rotation_from_euler("ZXZ", sol.family(0.2)), rot_z(0.7))
    True
    """
    seq = _parse_sequence(sequence)
    order = _parse_axes(axes)
    tol = tolerance(tol, "tol")
    check_tol = tolerance(check_tol, "check_tol")
    A = check_rotation(_numeric_matrix(R), tol=check_tol)
    if order == "moving":
        kind, sigma, sols, middle, fixed, value = _solve_moving(A, seq, tol)
    else:
        kind, sigma, sols, middle, fixed, value = _solve_moving(A, seq[::-1], tol)
        sols = tuple(s[::-1] for s in sols)
        if fixed == "difference":  # moving: last - first angle = value
            value = -value
    if kind == "regular":
        return EulerSolution(sequence=seq, axes=order, kind=kind, solutions=sols, measure=sigma, tol=tol,
                             reason=f"sigma = {sigma:.4g} > tol = {tol:g}: two solutions")
    combo = "first + third" if fixed == "sum" else "first - third"
    return EulerSolution(
        sequence=seq, axes=order, kind=kind, free=("first",), fixed=(("middle", middle), (combo, value)),
        measure=sigma, tol=tol,
        reason=(f"sigma = {sigma:.1e} <= tol = {tol:g}: the first and third rotations are about the same "
                f"line, only {combo} is fixed"))


# ----------------------------------------------------------------------------
# Axis-angle
# ----------------------------------------------------------------------------

def rotation_from_axis_angle(r, theta, unit_tol: float = CHECK_TOL):
    r"""Rotation by ``theta`` about the unit axis ``r`` (Rodrigues' formula).

    .. math:: R(r, \theta) = r r^T + (I - r r^T)\cos\theta + S(r)\sin\theta

    Parameters
    ----------
    r : sequence of 3 numbers or sympy expressions
        The axis. It must be a unit vector: it is **not** normalised, since a
        wrong length usually means a mistyped axis. Numbers must satisfy
        ``| |r| - 1 | <= unit_tol``; a symbolic axis without free symbols must
        have :math:`|r| = 1` exactly; a symbolic axis with free symbols is
        taken to be unit (this cannot be checked).
    theta : number or sympy expression [rad]
    unit_tol : float
        Tolerance on the norm of a numeric axis (default ``CHECK_TOL = 1e-9``),
        a finite real number >= 0.

    Returns
    -------
    R : float array, shape (3, 3), or sympy.Matrix

    Notes
    -----
    scipy equivalent: ``Rotation.from_rotvec(theta * r).as_matrix()``.

    Examples
    --------
    >>> import sympy as sp
    >>> r = (0, -sp.sqrt(2) / 2, sp.sqrt(2) / 2)
    >>> rotation_from_axis_angle(r, sp.pi / 6)
    Matrix([
    [sqrt(3)/2,       -sqrt(2)/4,       -sqrt(2)/4],
    [sqrt(2)/4,  sqrt(3)/4 + 1/2, -1/2 + sqrt(3)/4],
    [sqrt(2)/4, -1/2 + sqrt(3)/4,  sqrt(3)/4 + 1/2]])
    >>> rotation_from_axis_angle((1.0, 1.0, 0.0), 0.3)
    Traceback (most recent call last):
    ...
    ValueError: Expected r to be a unit vector (| |r| - 1 | <= 1e-09), got |r| = 1.41421; pass r / |r|.
    """
    unit_tol = tolerance(unit_tol, "unit_tol")
    bk, (axis, theta) = inputs({"r": vector(r, "r", 3), "theta": theta})
    if bk.symbolic:
        norm2 = sum(v**2 for v in axis)
        if not norm2.free_symbols:
            if sp.simplify(norm2 - 1) != 0:
                raise ValueError(
                    f"Expected r to be a unit vector (|r| = 1 exactly), got |r| = {sp.sqrt(norm2)}; pass r / |r|."
                )
    else:
        norm = math.sqrt(sum(v * v for v in axis))
        if abs(norm - 1) > unit_tol:
            raise ValueError(
                f"Expected r to be a unit vector (| |r| - 1 | <= {unit_tol:g}), got |r| = {norm:.6g}; pass r / |r|."
            )
    c, s = bk.cos(theta), bk.sin(theta)
    rrT = bk.matrix([[axis[m] * axis[n] for n in range(3)] for m in range(3)])
    R = rrT + (bk.eye(3) - rrT) * c + skew(axis) * s
    return R


@dataclass(frozen=True, kw_only=True)
class AxisAngleSolution(InverseSolution):
    """The solution of the inverse axis-angle problem, in the vocabulary of
    :class:`robotics1.results.InverseSolution`.

    Attributes
    ----------
    kind : {"regular", "singular"}
        Singular when :math:`|\\sin\\theta| \\le` ``tol``: either ``theta = 0``
        (R = I, the axis is undefined: ``free == ("r",)``) or ``theta = pi``
        (the two opposite axes ``r`` and ``-r`` give the same rotation).
    solutions : tuple of (rx, ry, rz, theta)
        Regular: ``(r, theta)`` and ``(-r, -theta)``; ``theta = pi``:
        ``(r, pi)`` and ``(-r, pi)``; ``theta = 0``: empty (any axis,
        :meth:`family`).
    fixed : tuple of (str, float)
        ``(("theta", theta),)``.
    measure : float
        The regularity measure :math:`|\\sin\\theta|`, from the skew part of R.
    theta : float
        The angle in [0, pi].
    axis : tuple of 3 floats, or None
        The unit axis that goes with ``theta`` (None when ``theta = 0``).
    """

    theta: float
    axis: tuple | None

    def __post_init__(self):
        super().__post_init__()
        if self.axis is not None:
            object.__setattr__(self, "axis", tuple(float(v) + 0.0 for v in self.axis))

    @property
    def case(self) -> str:
        """``"regular"``, ``"theta=0"`` or ``"theta=pi"``."""
        if self.kind == "regular":
            return "regular"
        return "theta=0" if self.axis is None else "theta=pi"

    def family(self, t):
        """``theta = 0``: the solution ``(rx, ry, rz, 0.0)`` for any unit axis ``t``."""
        self.free_value(0.0)
        _, ((x, y, z),) = inputs({"r": vector(t, "r", 3)}, symbolic=False)
        norm = math.sqrt(x * x + y * y + z * z)
        if not math.isclose(norm, 1.0, abs_tol=CHECK_TOL):
            raise ValueError(f"Expected r to be a unit vector, got |r| = {norm:.6g}.")
        return (x, y, z, 0.0)

    #: The text of :meth:`describe` by case (``str.format`` templates; the live widgets fill
    #: the same ones, :mod:`robotics1.jsgen`).
    TEXTS: ClassVar[dict] = {
        "theta=0": "singular: theta = 0 (R = I), the axis is undefined",
        "theta=pi": "singular: theta = pi, the two opposite axes +-{axis}",
        "regular": "regular: theta = {theta} rad about r = {axis} (or -theta about -r)",
    }

    def describe(self, decimals: int = 4) -> str:
        """One line of text naming the case (:attr:`TEXTS`)."""
        return self.TEXTS[self.case].format(theta=f"{self.theta:.{decimals}f}",
                                            axis=format_values(self.axis, decimals) if self.axis is not None else "")


def axis_angle_from_rotation(R, tol: float = SINGULAR_TOL, check_tol: float = CHECK_TOL) -> AxisAngleSolution:
    r"""Axis and angle of a rotation matrix (inverse of Rodrigues' formula).

    .. math::
        \cos\theta = \tfrac12(\mathrm{tr} R - 1),\quad
        \sin\theta = \tfrac12\|(R_{32}-R_{23},\,R_{13}-R_{31},\,R_{21}-R_{12})\|,\quad
        r = \frac{1}{2\sin\theta}\begin{pmatrix} R_{32}-R_{23}\\ R_{13}-R_{31}\\ R_{21}-R_{12}\end{pmatrix}

    with :math:`\theta = \mathrm{atan2}(\sin\theta, \cos\theta) \in [0, \pi]`.
    For :math:`\cos\theta < 0` the axis is read from the symmetric part,
    :math:`r r^T = (R + R^T - 2\cos\theta\, I) / (2(1 - \cos\theta))`, which stays
    accurate up to and at :math:`\theta = \pi`.

    Parameters
    ----------
    R : array_like, shape (3, 3), or sympy.Matrix without free symbols
    tol : float
        Singular when :math:`\sin\theta \le` ``tol`` (default ``SINGULAR_TOL = 1e-10``);
        a finite real number >= 0.
    check_tol : float
        Tolerance of the rotation check (default ``CHECK_TOL = 1e-9``), a
        finite real number >= 0.

    Returns
    -------
    AxisAngleSolution

    Notes
    -----
    scipy equivalent: ``Rotation.from_matrix(R).as_rotvec()`` (= theta r).

    Examples
    --------
    >>> sol = axis_angle_from_rotation(rot_x(0.5))
    >>> sol.kind, round(sol.theta, 4), sol.axis
    ('regular', 0.5, (1.0, 0.0, 0.0))
    >>> axis_angle_from_rotation(np.eye(3)).case
    'theta=0'
    >>> sol = axis_angle_from_rotation(rot_z(np.pi))
    >>> sol.case, sol.solutions
    ('theta=pi', ((0.0, 0.0, 1.0, 3.141592653589793), (0.0, 0.0, -1.0, 3.141592653589793)))
    """
    tol = tolerance(tol, "tol")
    check_tol = tolerance(check_tol, "check_tol")
    A = check_rotation(_numeric_matrix(R), tol=check_tol)
    v = np.array([A[2, 1] - A[1, 2], A[0, 2] - A[2, 0], A[1, 0] - A[0, 1]])
    s = 0.5 * float(np.linalg.norm(v))
    c = 0.5 * (float(np.trace(A)) - 1.0)
    theta = math.atan2(s, c)
    if s <= tol and c > 0:
        return AxisAngleSolution(kind="singular", theta=0.0, axis=None, free=("r",), fixed=(("theta", 0.0),),
                                 measure=s, tol=tol,
                                 reason=f"|sin theta| = {s:.1e} <= tol = {tol:g} and cos theta > 0: R = I")
    if c < 0:
        B = A + A.T - 2 * c * np.eye(3)  # 2 (1 - c) r r^T: a positive multiple of r r^T
        m = int(np.argmax(np.diag(B)))
        r = B[:, m] / np.linalg.norm(B[:, m])  # column m is r_m r (times that multiple)
        if s > tol and float(r @ v) < 0:
            r = -r
    else:
        r = v / (2 * s)
        r = r / np.linalg.norm(r)
    if s <= tol:
        return AxisAngleSolution(kind="singular", theta=math.pi, axis=r,
                                 solutions=((*r, math.pi), (*-r, math.pi)), fixed=(("theta", math.pi),),
                                 measure=s, tol=tol,
                                 reason=f"|sin theta| = {s:.1e} <= tol = {tol:g} and cos theta < 0: theta = pi")
    return AxisAngleSolution(kind="regular", theta=theta, axis=r,
                             solutions=((*r, theta), (*-r, -theta)), fixed=(("theta", theta),),
                             measure=s, tol=tol, reason=f"|sin theta| = {s:.4g} > tol = {tol:g}")
