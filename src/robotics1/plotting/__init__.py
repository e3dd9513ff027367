"""Drawing for the book: figures and offscreen animations (the only part of
the package that imports matplotlib).

Modules: :mod:`~robotics1.plotting.animation` (embed a ``FuncAnimation`` in a
static page), :mod:`~robotics1.plotting.frames` (3D axes, frames, cylinders),
:mod:`~robotics1.plotting.robots` (DH chains in 2D and 3D, planar
workspaces), :mod:`~robotics1.plotting.gears` (gear trains),
:mod:`~robotics1.plotting.live` (one figure redrawn in place for a widget).

One API: every artist class takes the axes first (``FrameArtist(ax, ...)``,
``CylinderArtist(ax, ...)``, ``RobotArtist2D(ax, chain, q)``,
``GearTrainArtist(ax, train)``), names its parts as public attributes (its
``frames`` by label, ``axis_label("z")``, ...) and has a ``set_data`` (or
``set_angles``) method that a ``FuncAnimation`` can drive, returning its
matplotlib artists; every ``plot_*`` function takes ``ax=None`` as a keyword
(a new axes when None) and returns the axes.
"""
