"""robotics1: the helper package of the Robotics 1 midterm book.

One module per topic; import the one you need::

    from robotics1 import rotations, transmission
    from robotics1.checks import assert_printed

Every formula works on floats (float ``numpy`` arrays out) and on sympy
symbols (``sympy.Matrix`` / expressions out) from one definition: see
:mod:`robotics1._backend`. Plotting lives in :mod:`robotics1.plotting`, which
is the only part that imports matplotlib.
"""

__version__ = "0.1.0"
