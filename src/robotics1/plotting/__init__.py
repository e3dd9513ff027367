"""Drawing for the book: figures and offscreen animations (the only part of
the package that imports matplotlib).

Modules: :mod:`~robotics1.plotting.animation` (embed a ``FuncAnimation`` in a
static page), :mod:`~robotics1.plotting.frames` (3D axes, frames, cylinders),
:mod:`~robotics1.plotting.robots` (DH chains in 2D and 3D, planar
workspaces), :mod:`~robotics1.plotting.gears` (gear trains),
:mod:`~robotics1.plotting.live` (one figure redrawn in place for a widget),
:mod:`~robotics1.plotting.chapters` (each chapter's figures and animations,
one named function each, so that a chapter's cells stay short).

One API: every artist class takes the axes first (``FrameArtist(ax, ...)``,
``CylinderArtist(ax, ...)``, ``GroundArtist(ax)``, ``RobotArtist2D(ax, chain, q)``,
``GearTrainArtist(ax, train)``), names its parts as public attributes (its
``frames`` by label, ``axis_label("z")``, ``origin_text``, ...), takes as
options what a figure needs to keep its labels off bodies and links (a length
and a label distance per axis, labels beside their axes, a distance per
workspace corner), and has a ``set_data`` (or ``set_angles``,
``set_limits``) method that a ``FuncAnimation`` can drive, returning its
matplotlib artists; every ``plot_*`` function takes ``ax=None`` as a keyword
(a new axes when None) and returns the axes.

Importing this package changes nothing outside it (no IPython hook, no
matplotlib backend chosen). The tool that stores the chapters' outputs,
``./run refresh``, switches on the PNG metadata that the book's legibility
test reads (every figure output states its smallest font size) by calling
:func:`~robotics1.plotting.pngmeta.enable_in_ipython` in each kernel before
the first cell runs; a notebook or a test that wants it calls it too.
"""
