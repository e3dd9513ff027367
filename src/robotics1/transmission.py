r"""Gear transmissions, inertia matching and incremental encoders.

A :class:`GearTrain` is a chain of toothed gears, each meshing the next
(gear 0 on the motor, the last one on the link). At an external mesh the two
gears turn in opposite senses and their angles are in the inverse ratio of
their radii:

.. math:: r_i \, \theta_i = - r_{i+1} \, \theta_{i+1}.

So the angle of gear ``a`` per unit angle of gear ``b`` is

.. math:: \frac{\theta_a}{\theta_b} = (-1)^{|b-a|} \frac{r_b}{r_a},

and the *reduction ratio* between them, the magnitude, is ``r_b / r_a``
(the textbook's :math:`n`: :math:`\theta_m = n \theta_l`).

Every function works on numbers and on sympy symbols: exact data (sympy
``Rational``/``Integer``, with plain ints next to them) give exact results,
floats give floats.

Examples
--------
>>> train = GearTrain([0.5, 40, 10], names=["motor", "encoder", "link"])
>>> train.reduction("motor", "encoder"), train.reduction("encoder", "link"), train.reduction("motor", "link")
(80.0, 0.25, 20.0)
>>> train.sense("motor", "encoder"), train.sense("motor", "link")
(-1, 1)
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass

import sympy as sp
from sympy.core.evalf import PrecisionExhausted

from ._backend import inputs
from .validation import finite, integer, positive, short, tolerance

#: The most counts per turn :func:`encoder_pulses_per_turn` answers: 2**53, the
#: largest range in which every whole number is a float (beyond it the least
#: count cannot be told from its neighbours in floats, and an exact count
#: would need hundreds of digits of a transcendental number to round up).
MAX_COUNTS = 2**53

_counts, _rel_tol, _N, _quadrature = sp.symbols("counts rel_tol N quadrature", positive=True)
_below = sp.floor(_counts)
#: How :func:`encoder_pulses_per_turn` rounds the counts per turn of float data: down to the
#: whole number below when the excess is within ``rel_tol * counts`` (the rounding of the
#: division: 360 / (3.0 * 0.3) = 400.00000000000006), else up (a sympy expression of the symbols
#: ``counts rel_tol``; the live widgets' JavaScript is printed from it, :mod:`robotics1.jsgen`).
PULSES_RULE = sp.Piecewise((_below, _counts - _below <= _rel_tol * _counts), (sp.ceiling(_counts), True))
_pulses = sp.lambdify((_counts, _rel_tol), PULSES_RULE, "math")
#: :func:`disc_lines`: ``ceil(N / quadrature)`` (a sympy expression, printed for the live widgets).
DISC_LINES_RULE = sp.ceiling(_N / _quadrature)

__all__ = [
    "GearTrain",
    "link_acceleration",
    "optimal_reduction",
    "matched_link_inertia",
    "encoder_pulses_per_turn",
    "disc_lines",
    "speed_from_pulse_rate",
]


@dataclass(frozen=True)
class GearTrain:
    """A chain of gears, each meshing the next one externally.

    Parameters
    ----------
    radii : sequence of positive numbers or sympy expressions
        Pitch radii, from the motor gear to the link gear (any length unit);
        all converted together (one sympy radius makes every radius exact).
    names : sequence of str, optional
        A name per gear, usable wherever an index is.
    """

    radii: tuple
    names: tuple = ()

    def __init__(self, radii, names=None):
        radii = list(radii)
        _, radii = inputs({f"radius {i}": r for i, r in enumerate(radii)})
        radii = tuple(positive(r, f"radius {i}") for i, r in enumerate(radii))
        if len(radii) < 2:
            raise ValueError(f"Expected at least 2 gears, got {len(radii)}.")
        names = tuple(names) if names is not None else tuple(str(i) for i in range(len(radii)))
        if len(names) != len(radii):
            raise ValueError(f"Expected {len(radii)} names, one per gear, got {len(names)}.")
        object.__setattr__(self, "radii", radii)
        object.__setattr__(self, "names", names)

    def index(self, gear) -> int:
        """The position of ``gear`` (a name or an index) in the train."""
        if isinstance(gear, str):
            if gear not in self.names:
                raise ValueError(f"Expected a gear name among {list(self.names)}, got {gear!r}.")
            return self.names.index(gear)
        if isinstance(gear, numbers.Integral) and not isinstance(gear, bool) and 0 <= gear < len(self.radii):
            return int(gear)
        raise ValueError(f"Expected a gear index 0..{len(self.radii) - 1} or a name, got {gear!r}.")

    def reduction(self, a, b):
        """Reduction ratio ``|theta_a / theta_b| = r_b / r_a`` (e.g. motor over link: n)."""
        ia, ib = self.index(a), self.index(b)
        return finite(self.radii[ib] / self.radii[ia], f"radius {ib}", self.radii[ib],
                      f"the reduction radius {ib} / radius {ia} (radius {ia} = {self.radii[ia]})")

    def sense(self, a, b) -> int:
        """+1 if gears ``a`` and ``b`` turn in the same sense, -1 if opposite."""
        return -1 if abs(self.index(a) - self.index(b)) % 2 else 1

    def ratio(self, a, b):
        """Signed ratio ``theta_a / theta_b = sense * reduction``."""
        return self.sense(a, b) * self.reduction(a, b)

    def angle(self, of, given, value):
        """Angle (or speed, or acceleration) of gear ``of`` when gear ``given`` has ``value``."""
        _, (ratio, value) = inputs({"ratio": self.ratio(of, given), "value": value})
        return finite(ratio * value, "value", value, f"the angle ratio * value (ratio = {ratio})")


def link_acceleration(tau_m, J_m, J_l, n):
    r"""Link acceleration produced by a motor torque through a reduction ``n``.

    With no gravity and no friction, the torque balance on the motor axis,
    :math:`\tau_m = J_m \ddot\theta_m + J_l \ddot\theta_l / n` with
    :math:`\ddot\theta_m = n \ddot\theta_l`, gives

    .. math:: \ddot\theta_l = \frac{n \, \tau_m}{J_m n^2 + J_l}.

    Parameters
    ----------
    tau_m : real
        Motor torque [Nm] (any sign).
    J_m : positive
        Motor inertia [kg m^2].
    J_l : non-negative
        Link inertia [kg m^2].
    n : positive
        Reduction ratio, motor angle per link angle.

    Examples
    --------
    >>> round(link_acceleration(10, 7.1e-4, 0.284, 20), 2)
    352.11
    """
    _, (tau_m, J_m, J_l, n) = inputs({"tau_m": tau_m, "J_m": J_m, "J_l": J_l, "n": n})
    positive(J_m, "J_m"), positive(J_l, "J_l", allow_zero=True), positive(n, "n")
    # n * n, not n**2: a float square too large is inf (then refused), not an OverflowError
    denominator = finite(J_m * (n * n) + J_l, "n", n, f"J_m n^2 + J_l (J_m = {J_m}, J_l = {J_l})")
    if denominator == 0:   # floats: J_m n^2 underflowed, the acceleration would be beyond floats
        raise ValueError(f"Expected n such that J_m n^2 + J_l is not 0 in floats (J_m = {J_m}, J_l = {J_l}), "
                         f"got {short(n)}.")
    return finite(n * tau_m / denominator, "n", n, f"n tau_m / (J_m n^2 + J_l) (tau_m = {tau_m})")


def optimal_reduction(J_m, J_l):
    r"""The reduction ratio that maximises the link acceleration for a given
    motor torque: :math:`n^\star = \sqrt{J_l / J_m}` (from
    :math:`\partial \ddot\theta_l / \partial n = 0`).

    Examples
    --------
    >>> round(float(optimal_reduction(7.1e-4, 0.284)), 6)
    20.0
    """
    bk, (J_m, J_l) = inputs({"J_m": J_m, "J_l": J_l})
    ratio = finite(positive(J_l, "J_l") / positive(J_m, "J_m"), "J_l", J_l, f"J_l / J_m (J_m = {J_m})")
    return bk.sqrt(ratio)


def matched_link_inertia(J_m, n):
    r"""The link inertia for which the reduction ``n`` is optimal (inertia
    matching): :math:`J_l = J_m n^2`.

    Examples
    --------
    >>> round(matched_link_inertia(7.1e-4, 20), 6)
    0.284
    """
    _, (J_m, n) = inputs({"J_m": J_m, "n": n})
    n = positive(n, "n")
    return finite(positive(J_m, "J_m") * (n * n), "n", n, f"J_m n^2 (J_m = {J_m})")


def encoder_pulses_per_turn(link_resolution_deg, encoder_per_link, rel_tol=1e-9):
    r"""Counts per turn an encoder needs to resolve ``link_resolution_deg`` on the link.

    The encoder turns ``encoder_per_link`` times per link turn (``theta_e =
    n_el theta_l`` in magnitude), so one link step of :math:`\Delta_l` degrees
    is :math:`\Delta_e = n_{el} \Delta_l` degrees on the encoder axis, and the
    encoder needs :math:`N = \lceil 360 / \Delta_e \rceil` counts per turn.

    Parameters
    ----------
    link_resolution_deg : positive number or sympy Rational
        Wanted resolution on the link side [deg].
    encoder_per_link : positive number
        Encoder turns per link turn (the reduction from encoder to link).
    rel_tol : float
        With float data, ``360 / Delta_e`` is rounded up only when it exceeds
        an integer by more than this relative amount, so that binary rounding
        (360 / (3.0 * 0.3) = 400.00000000000006) does not add a count. Default 1e-9.

    Returns
    -------
    int

    Raises
    ------
    ValueError
        Non-positive data, or more than ``MAX_COUNTS`` (2**53) counts per turn.

    Examples
    --------
    >>> encoder_pulses_per_turn(0.01, 0.25)
    144000
    >>> import sympy as sp
    >>> encoder_pulses_per_turn(sp.Rational(1, 100), sp.Rational(1, 4))
    144000
    """
    bk, (res, k) = inputs({"link_resolution_deg": link_resolution_deg, "encoder_per_link": encoder_per_link})
    positive(res, "link_resolution_deg"), positive(k, "encoder_per_link")
    rel_tol = tolerance(rel_tol, "rel_tol")
    step = k * res                      # a float product may underflow to 0: no counts then
    size = float(sp.N(360 / step, 20)) if bk.symbolic else (360 / step if step > 0 else math.inf)
    # exact data compared exactly: 2**53 + 1 counts round to the float 2**53
    if not (bool(360 / step <= MAX_COUNTS) if bk.symbolic else size <= MAX_COUNTS):
        raise ValueError(f"Expected link_resolution_deg such that the counts per turn 360 / (encoder_per_link "
                         f"* link_resolution_deg) are at most 2**53, got {short(link_resolution_deg)} (with "
                         f"encoder_per_link = {short(encoder_per_link)}: {size:.4g} counts).")
    counts = 360 / step
    if bk.symbolic:
        try:
            return int(sp.ceiling(counts))
        except PrecisionExhausted:      # a whole number sympy cannot tell from its neighbours unsimplified
            return int(sp.ceiling(sp.simplify(counts)))
    return int(_pulses(counts, rel_tol))          # PULSES_RULE


def disc_lines(pulses_per_turn: int, quadrature: int = 4) -> int:
    """Lines on the optical disc for ``pulses_per_turn`` counts after
    electronic quadrature (x4 by default): ``ceil(N / quadrature)``.

    Examples
    --------
    >>> disc_lines(144000)
    36000
    """
    if isinstance(quadrature, bool) or quadrature not in (1, 2, 4):
        raise ValueError(f"Expected quadrature to be 1, 2 or 4, got {quadrature!r}.")
    return -(-integer(pulses_per_turn, "pulses_per_turn", minimum=1) // quadrature)


def speed_from_pulse_rate(pulse_rate, pulses_per_turn):
    """Average speed of the encoder axis [turns/s] from its count rate [pulses/s].

    Examples
    --------
    >>> round(speed_from_pulse_rate(100, 144000), 8)
    0.00069444
    """
    _, (rate, per_turn) = inputs({"pulse_rate": pulse_rate, "pulses_per_turn": pulses_per_turn})
    return finite(rate / positive(per_turn, "pulses_per_turn"), "pulse_rate", rate,
                  f"pulse_rate / pulses_per_turn (pulses_per_turn = {per_turn})")
