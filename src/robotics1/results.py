"""One result vocabulary for every inverse problem of the package.

An inverse problem (Euler/RPY angles of a rotation, axis-angle of a
rotation, inverse kinematics of a robot) returns an
:class:`InverseSolution`: an immutable record that names its case and says
what is known and what is not. Every field has the same meaning in every
problem:

=============  ==============================================================
``kind``       the case: ``"regular"`` (every solution listed), a kind
               starting with ``"singular"`` (infinitely many solutions with
               a free parameter, or a solution on a singular set), ``"none"``
``solutions``  tuple of solutions, each a tuple of floats (empty when there
               are infinitely many or none)
``free``       names of the free parameters (``()`` when none);
               :meth:`InverseSolution.family` gives the solution for a value
``fixed``      ``(name, value)`` pairs: what the data fix although a
               parameter is free (``dict(sol.fixed)`` reads them by name)
``reason``     why this case, in words, with the numbers that decided it
``measure``    the regularity measure that decided the case (its meaning is
               documented by each problem; regular when above ``tol``)
``tol``        the tolerance that decided the case
=============  ==============================================================

and :meth:`InverseSolution.describe` is its one line of text (``str(sol)``
adds the reason). The problems subclass it with their own data:
:class:`robotics1.rotations.EulerSolution`,
:class:`robotics1.rotations.AxisAngleSolution`,
:class:`robotics1.models.rppr_robot.RPPRInverse`.

Examples
--------
>>> sol = InverseSolution(kind="regular", solutions=((0.5, -0.0),), reason="one root",
...                       measure=1.0, tol=1e-10)
>>> sol.describe(), str(sol)
('regular: (0.5000, 0.0000)', 'regular: (0.5000, 0.0000)  [one root]')
>>> sol.family(0.0)
Traceback (most recent call last):
...
ValueError: Expected a result with a free parameter, got kind 'regular' (free = ()).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from .validation import real

__all__ = ["InverseSolution", "format_values"]


def format_values(values, decimals: int = 4) -> str:
    """``(v1, v2, ...)`` at ``decimals`` decimals (``-0.0`` shown as ``0.0000``)."""
    return "(" + ", ".join(f"{float(v) + 0.0:.{decimals}f}" for v in values) + ")"


def _plain(value):
    """A Python float, ``-0.0`` turned into ``0.0`` (clean reprs and equality)."""
    return float(value) + 0.0


@dataclass(frozen=True, kw_only=True)
class InverseSolution:
    """The classified solution of an inverse problem (see the module docstring).

    Attributes
    ----------
    kind : str
        One of the class's ``KINDS``.
    solutions : tuple of tuples of float
    free : tuple of str
    fixed : tuple of (str, float)
    reason : str
    measure : float
    tol : float
    """

    #: The cases this problem can have.
    KINDS: ClassVar[tuple] = ("regular", "singular", "none")

    kind: str
    solutions: tuple = ()
    free: tuple = ()
    fixed: tuple = ()
    reason: str = ""
    measure: float = 0.0
    tol: float = 0.0

    def __post_init__(self):
        if self.kind not in self.KINDS:
            raise ValueError(f"Expected kind to be one of {', '.join(map(repr, self.KINDS))}, got {self.kind!r}.")
        object.__setattr__(self, "solutions", tuple(tuple(_plain(v) for v in s) for s in self.solutions))
        object.__setattr__(self, "free", tuple(str(f) for f in self.free))
        object.__setattr__(self, "fixed", tuple((str(k), _plain(v)) for k, v in self.fixed))
        object.__setattr__(self, "measure", _plain(self.measure))
        object.__setattr__(self, "tol", _plain(self.tol))

    @property
    def is_regular(self) -> bool:
        return self.kind == "regular"

    @property
    def is_singular(self) -> bool:
        """True for every kind that starts with ``"singular"``."""
        return self.kind.startswith("singular")

    def value_of(self, name: str) -> float:
        """The value of the fixed quantity ``name`` (see ``fixed``)."""
        values = dict(self.fixed)
        if name not in values:
            raise ValueError(f"Expected one of the fixed names {list(values)}, got {name!r}.")
        return values[name]

    def free_value(self, t):
        """``t`` checked as a value of the free parameter: ``ValueError``
        unless this result has one (for :meth:`family`)."""
        if not self.free:
            raise ValueError(f"Expected a result with a free parameter, got kind {self.kind!r} (free = ()).")
        return real(t, self.free[0])

    def family(self, t):
        """The solution whose free parameter is ``t`` (a problem with a free
        parameter overrides this)."""
        self.free_value(t)
        raise NotImplementedError  # pragma: no cover - every free problem overrides it

    #: The text of :meth:`describe`: with solutions, with a free parameter, with none
    #: (``str.format`` templates; the live widgets fill the same ones, :mod:`robotics1.jsgen`).
    TEXTS: ClassVar[dict] = {"solutions": "{kind}: {solutions}", "free": "{kind}: {free} free, {fixed}",
                             "none": "{kind}: no solution"}

    def describe(self, decimals: int = 4) -> str:
        """One line: the kind and the solutions (or what is free and fixed), by :attr:`TEXTS`."""
        if self.solutions:
            return self.TEXTS["solutions"].format(
                kind=self.kind, solutions="  and  ".join(format_values(s, decimals) for s in self.solutions))
        if self.free:
            return self.TEXTS["free"].format(kind=self.kind, free=", ".join(self.free),
                                             fixed=", ".join(f"{k} = {v:.{decimals}f}" for k, v in self.fixed))
        return self.TEXTS["none"].format(kind=self.kind)

    def __str__(self) -> str:
        return f"{self.describe()}  [{self.reason}]"
