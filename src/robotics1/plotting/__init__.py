"""Drawing for the book: figures and offscreen animations (the only part of
the package that imports matplotlib).

Modules: :mod:`~robotics1.plotting.animation` (embed a ``FuncAnimation`` in a
static page), :mod:`~robotics1.plotting.gears` (gear trains); the 3D frame
artist and the robot drawings come with the chapters that use them.
"""
