r"""3D drawing of frames and bodies at a pose, reused by every 3D chapter.

* :func:`make_3d_axes`: a 3D axes with equal aspect (a metre is as long on
  every axis) and the world axes labelled ``x_w, y_w, z_w``;
* :func:`plot_frame` / :class:`FrameArtist`: a reference frame drawn as three
  unit segments, x red, y green, z blue, labelled like :math:`x_c`;
* :func:`plot_cylinder` / :class:`CylinderArtist`: a cylinder surface at a
  pose, axis along the frame's z, centred at its origin, with a mark (a stripe
  along its side and a radius on each face, along the frame's x) so that a
  rotation about its own axis shows;
* :func:`plot_ground` / :class:`GroundArtist`: a light rectangle of the plane ``z = 0``.

A pose ``T`` is a 4x4 homogeneous transform (checked with
:func:`robotics1.transforms.check_transform`) or a 3x3 rotation (then the
frame sits at the origin); float arrays and numeric ``sympy.Matrix`` both work.
The artists have ``set_data(T)`` returning their matplotlib artists, so a
``FuncAnimation`` can move them (the model is pytransform3d's ``Frame``).

Examples
--------
>>> import numpy as np
>>> from robotics1.transforms import transform_from
>>> ax = make_3d_axes(limits=[(0, 1), (-1, 1), (0, 0.5)])
>>> ax = plot_frame(np.eye(4), ax=ax, length=0.3, label="w")
>>> cyl = CylinderArtist(ax, radius=0.1, height=0.5,
...                      T=transform_from([[0, 0, 1], [1, 0, 0], [0, 1, 0]], [0.25, 0, 0.1]))
>>> frame = FrameArtist(ax, length=0.2, label="c")
>>> artists = frame.set_data(cyl.T)
>>> len(artists)
7
>>> import matplotlib.pyplot as plt; plt.close("all")
"""

from __future__ import annotations

import numbers

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import to_rgba
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from ..transforms import check_transform
from ..validation import choice, integer, number, positive, vector

__all__ = [
    "AXIS_COLORS",
    "make_3d_axes",
    "plot_frame",
    "FrameArtist",
    "plot_cylinder",
    "CylinderArtist",
    "plot_ground",
    "GroundArtist",
    "pose_array",
    "positive_size",
]

AXIS_COLORS = ("tab:red", "tab:green", "tab:blue")
"""Colours of the x, y and z axes of a drawn frame."""

# A drawing needs no more precision than a pixel: poses computed in floats, or
# from values printed at 4 decimals, must be accepted.
DRAW_TOL = 1e-3


def pose_array(T, tol: float = DRAW_TOL) -> np.ndarray:
    """``T`` as a checked float 4x4 array: a 4x4 transform, or a 3x3 rotation
    placed at the origin.

    Examples
    --------
    >>> pose_array(np.eye(3))[:, 3]
    array([0., 0., 0., 1.])
    >>> pose_array(np.ones((2, 2)))
    Traceback (most recent call last):
    ...
    ValueError: Expected a pose: a 4x4 homogeneous transform or a 3x3 rotation, got shape (2, 2).
    """
    try:
        M = np.array(T.tolist() if hasattr(T, "tolist") and not isinstance(T, np.ndarray) else T, dtype=float)
    except (TypeError, ValueError) as err:
        raise ValueError(f"Expected a numeric pose to draw (no free symbols), got {T!r}.") from err
    if M.shape == (3, 3):
        M = np.block([[M, np.zeros((3, 1))], [np.zeros((1, 3)), np.ones((1, 1))]])
    elif M.shape != (4, 4):
        raise ValueError(f"Expected a pose: a 4x4 homogeneous transform or a 3x3 rotation, got shape {M.shape}.")
    return np.asarray(check_transform(M, tol=tol), dtype=float)


def positive_size(value, name: str) -> float:
    """A drawn size: a positive number, as a float (``ValueError`` otherwise)."""
    return positive(number(value, name), name)


def _per_axis(value, name: str) -> np.ndarray:
    """One positive size for each of x, y and z: a number for all three, or three numbers."""
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        return np.full(3, positive_size(value, name))
    return np.array([positive_size(v, f"{name}[{k}]") for k, v in enumerate(vector(value, name, 3))])


def _limits(limits):
    if limits is None:
        return [(-1.0, 1.0)] * 3
    if isinstance(limits, numbers.Real) and not isinstance(limits, bool):
        s = positive_size(limits, "limits")
        return [(-s, s)] * 3
    try:
        pairs = [(float(lo), float(hi)) for lo, hi in limits]
    except (TypeError, ValueError):
        pairs = None
    if pairs is None or len(pairs) != 3 or any(not lo < hi for lo, hi in pairs):
        raise ValueError(f"Expected limits to be a positive number or three (low, high) pairs with low < high, "
                         f"got {limits!r}.")
    return pairs


def make_3d_axes(ax=None, limits=None, figsize=(5, 4), elev: float = 22.0, azim: float = -50.0,
                 labels=("$x_w$", "$y_w$", "$z_w$"), ticks: bool = True, zoom: float = 1.0):
    """A 3D axes with equal aspect.

    Parameters
    ----------
    ax : matplotlib 3D axes, optional
        Reuse this one (it must have ``projection="3d"``); by default a new
        figure of size ``figsize`` is made.
    limits : float or three (low, high) pairs, optional
        ``s`` means ``[-s, s]`` on every axis; default ``[-1, 1]``. The box's
        sides are proportional to the ranges, so the aspect is equal.
    elev, azim : float
        The view, in degrees (as ``Axes3D.view_init``).
    labels : three str or None
        The axis labels (world axes by default); None leaves them empty.
    ticks : bool
        False hides the tick labels (for small animation frames).
    zoom : float
        Enlarge the box within the axes (``Axes3D.set_box_aspect``'s zoom;
        above 1 trims matplotlib's wide 3D margins).

    Returns
    -------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
    """
    if ax is None:
        fig = plt.figure(figsize=figsize)
        ax = fig.add_subplot(projection="3d")
    elif getattr(ax, "name", None) != "3d":
        raise ValueError(f"Expected a 3D axes (projection='3d'), got {type(ax).__name__}.")
    pairs = _limits(limits)
    ax.set_xlim(*pairs[0])
    ax.set_ylim(*pairs[1])
    ax.set_zlim(*pairs[2])
    ax.set_box_aspect([hi - lo for lo, hi in pairs], zoom=positive_size(zoom, "zoom"))
    ax.view_init(elev=elev, azim=azim)
    if labels is not None:
        ax.set_xlabel(labels[0])
        ax.set_ylabel(labels[1])
        ax.set_zlabel(labels[2])
    if not ticks:
        ax.set_xticklabels([])
        ax.set_yticklabels([])
        ax.set_zticklabels([])
    return ax


class FrameArtist:
    """A reference frame drawn in a 3D axes, movable with :meth:`set_data`.

    Parameters
    ----------
    ax : matplotlib 3D axes
    T : pose, optional
        4x4 transform or 3x3 rotation; identity by default.
    length : float or three floats
        Length of each drawn axis, in data units: one for all, or one per
        axis (x, y, z), e.g. a world frame whose axes reach past a body.
    label : str, optional
        The frame's name: ``"c"`` labels the axes :math:`x_c, y_c, z_c`
        (a LaTeX subscript such as ``"in"`` or ``"0"`` works too).
    linewidth : float
    colors : three colours
        Of x, y and z (red, green, blue by default).
    fontsize : float
    origin : bool
        Also mark the origin with a dot.
    label_at : float or three floats, optional
        Distance from the origin of each axis label, in data units (default
        1.15 times the axis's length: a little past its tip).
    names : bool
        Label the axes (with ``label``); False leaves them unnamed, e.g. a
        world frame in a box whose axes are already named.
    origin_label : bool
        Also label the origin :math:`O_{label}` (needs ``label``), below and
        right of the point.
    origin_offset : three floats
        Where the origin's label sits, from the origin along the frame's
        own axes (data units), e.g. to keep it off a body drawn there.
    clip : bool
        Hide what leaves the axes' limits (matplotlib's ``axlim_clip``), for
        a view that follows a moving body.

    Attributes
    ----------
    T : array, shape (4, 4)
        The pose drawn now.
    lengths : array, shape (3,)
        The drawn length of each axis (``length`` is their largest).
    lines : list of 3 matplotlib lines
        The x, y and z axes (also :meth:`axis_line`).
    texts : list of 3 matplotlib texts, or empty without a label or names
        Their labels (also :meth:`axis_label`).
    dot : matplotlib line or None
        The origin.
    origin_text : matplotlib text or None
        The origin's label.

    Examples
    --------
    A world frame whose x axis is drawn longer, with its origin named:

    >>> ax = make_3d_axes(limits=1.0)
    >>> world = FrameArtist(ax, length=(0.7, 0.3, 0.3), label="w", origin_label=True,
    ...                     origin_offset=(0, -0.05, 0))
    >>> bool(np.allclose(world.axis_label("x").get_position_3d(), [1.15 * 0.7, 0, 0]))
    True
    >>> world.origin_text.get_text()
    '  $O_{w}$'
    >>> bool(np.allclose(world.origin_text.get_position_3d(), [0, -0.05, 0]))
    True
    >>> plt.close("all")
    """

    def __init__(self, ax, T=None, length=1.0, label: str | None = None, linewidth: float = 2.0,
                 colors=AXIS_COLORS, fontsize: float = 10.0, origin: bool = True, label_at=None,
                 names: bool = True, origin_label: bool = False, origin_offset=(0.0, 0.0, 0.0),
                 clip: bool = False):
        self.ax = ax
        self.lengths = _per_axis(length, "length")
        self.length = float(self.lengths.max())
        self.label_at = 1.15 * self.lengths if label_at is None else _per_axis(label_at, "label_at")
        if len(colors) != 3:
            raise ValueError(f"Expected three colours (x, y, z), got {colors!r}.")
        if origin_label and label is None:
            raise ValueError("Expected a label to name the origin with (origin_label=True), got label=None.")
        self.origin_offset = np.array(vector(origin_offset, "origin_offset", 3), dtype=float)
        clip = bool(clip)
        self.lines = [ax.plot([0, 0], [0, 0], [0, 0], color=c, lw=linewidth, solid_capstyle="round",
                              axlim_clip=clip)[0]
                      for c in colors]
        self.texts = []
        if label is not None and names:
            self.texts = [ax.text(0, 0, 0, f"${n}_{{{label}}}$", color=c, fontsize=fontsize,
                                  ha="center", va="center", axlim_clip=clip)
                          for n, c in zip("xyz", colors)]
        self.dot = ax.plot([0], [0], [0], "o", color="k", ms=2.5, axlim_clip=clip)[0] if origin else None
        self.origin_text = None
        if origin_label:
            self.origin_text = ax.text(0, 0, 0, f"  $O_{{{label}}}$", fontsize=fontsize, va="top",
                                       axlim_clip=clip)
        self.set_data(np.eye(4) if T is None else T)

    @property
    def artists(self):
        """Every matplotlib artist of the frame (for ``FuncAnimation(blit=...)``)."""
        return [*self.lines, *self.texts, *(a for a in (self.dot, self.origin_text) if a is not None)]

    def axis_line(self, axis: str):
        """The line drawn for ``axis`` ("x", "y" or "z")."""
        return self.lines["xyz".index(choice(axis, "axis", ("x", "y", "z")))]

    def axis_label(self, axis: str):
        """The label of ``axis`` ("x", "y" or "z"); ``ValueError`` for a frame drawn without labels."""
        if not self.texts:
            raise ValueError("Expected a frame drawn with its axes named (a label and names=True), "
                             "got none.")
        return self.texts["xyz".index(choice(axis, "axis", ("x", "y", "z")))]

    def set_data(self, T):
        """Move the frame to the pose ``T``; returns :attr:`artists`."""
        self.T = pose_array(T)
        o, R = self.T[:3, 3], self.T[:3, :3]
        for k, line in enumerate(self.lines):
            tip = o + self.lengths[k] * R[:, k]
            # arrays, not lists: matplotlib's axlim_clip (clip=True) needs them
            line.set_data_3d(*np.column_stack([o, tip]))
        for k, text in enumerate(self.texts):
            text.set_position_3d(o + self.label_at[k] * R[:, k])
        if self.dot is not None:
            self.dot.set_data_3d(*o[:, None])
        if self.origin_text is not None:
            self.origin_text.set_position_3d(o + R @ self.origin_offset)
        return self.artists


def plot_frame(T, ax=None, length: float = 1.0, label: str | None = None, **kwargs):
    """Draw the frame at pose ``T`` (4x4 transform or 3x3 rotation) and return ``ax``.

    ``ax=None`` makes a new axes with :func:`make_3d_axes`; the other keywords
    go to :class:`FrameArtist` (``linewidth``, ``colors``, ``fontsize``, ``origin``).
    """
    if ax is None:
        ax = make_3d_axes()
    FrameArtist(ax, T, length=length, label=label, **kwargs)
    return ax


class CylinderArtist:
    """A cylinder at a pose: axis along the frame's z, centred at the frame's
    origin, flat faces at ``z = ±height/2``; movable with :meth:`set_data`.

    The side is ``n_sides`` flat panels, shaded by a fixed light so that the
    body reads as round. A mark along the frame's x (a stripe along the side
    and a radius on each face, colour ``mark_color``) shows how far it has
    turned about its own axis.

    Parameters
    ----------
    ax : matplotlib 3D axes
    radius, height : float
    T : pose, optional
        Identity by default.
    color : colour
        Of the surface; ``alpha`` is its opacity (see-through by default, so
        that a frame drawn at the centre stays visible).
    mark_color : colour or None
        None draws no mark.
    n_sides : int
    """

    _LIGHT = np.array([-0.4, -0.6, 0.7]) / np.linalg.norm([-0.4, -0.6, 0.7])

    def __init__(self, ax, radius: float, height: float, T=None, color="tab:gray", alpha: float = 0.35,
                 mark_color="tab:orange", mark_width: float = 2.5, n_sides: int = 36,
                 edgecolor="none"):
        self.ax = ax
        self.radius = positive_size(radius, "radius")
        self.height = positive_size(height, "height")
        n_sides = integer(n_sides, "n_sides", minimum=3)
        self._rgba = np.array(to_rgba(color, alpha))
        a = np.linspace(0.0, 2.0 * np.pi, n_sides + 1)
        c, s = np.cos(a), np.sin(a)
        r, h2 = self.radius, self.height / 2.0
        # Local geometry (the cylinder's own frame), homogeneous points as rows.
        side = [[[r * c[k], r * s[k], -h2], [r * c[k + 1], r * s[k + 1], -h2],
                 [r * c[k + 1], r * s[k + 1], h2], [r * c[k], r * s[k], h2]] for k in range(n_sides)]
        caps = [[[r * c[k], r * s[k], z] for k in range(n_sides)] for z in (-h2, h2)]
        # Every face gets the same number of vertices (a face's last vertex
        # repeated): matplotlib pads faces of unequal length with uninitialised
        # memory, on which numpy can warn at random while projecting.
        m = max(4, n_sides)
        self._faces = [np.array(f + [f[-1]] * (m - len(f))) for f in side + caps]
        mid = (a[:-1] + a[1:]) / 2.0
        self._normals = np.vstack([np.column_stack([np.cos(mid), np.sin(mid), np.zeros(n_sides)]),
                                   [[0, 0, -1], [0, 0, 1]]])
        self.surface = Poly3DCollection([f for f in self._faces], edgecolor=edgecolor, linewidths=0.3)
        ax.add_collection3d(self.surface, autolim=False)
        # The mark: face-centre -> rim on the bottom face, along the side, rim -> centre on the top face.
        self._mark = np.array([[0, 0, -h2], [r, 0, -h2], [r, 0, h2], [0, 0, h2]], dtype=float)
        self.mark = (ax.plot(*self._mark.T, color=mark_color, lw=mark_width)[0]
                     if mark_color is not None else None)
        self.set_data(np.eye(4) if T is None else T)

    @property
    def artists(self):
        """Every matplotlib artist of the cylinder."""
        return [self.surface, *([self.mark] if self.mark is not None else [])]

    def set_data(self, T):
        """Move the cylinder to the pose ``T``; returns :attr:`artists`."""
        self.T = pose_array(T)
        R, o = self.T[:3, :3], self.T[:3, 3]
        self.surface.set_verts([f @ R.T + o for f in self._faces])
        light = np.clip((self._normals @ R.T) @ self._LIGHT, 0.0, 1.0)
        shade = 0.55 + 0.45 * light
        colors = np.tile(self._rgba, (len(shade), 1))
        colors[:, :3] *= shade[:, None]
        self.surface.set_facecolor(colors)
        if self.mark is not None:
            pts = self._mark @ R.T + o
            self.mark.set_data_3d(pts[:, 0], pts[:, 1], pts[:, 2])
        return self.artists


def plot_cylinder(T, radius: float, height: float, ax=None, **kwargs):
    """Draw a cylinder at pose ``T`` (see :class:`CylinderArtist`) and return ``ax``."""
    if ax is None:
        ax = make_3d_axes()
    CylinderArtist(ax, radius, height, T=T, **kwargs)
    return ax


class GroundArtist:
    """A light rectangle of the plane ``z`` (the ground), movable with
    :meth:`set_limits` (a view that follows a rolling body moves it with the
    axes' limits).

    Parameters
    ----------
    ax : matplotlib 3D axes
    xlim, ylim : (low, high), optional
        The rectangle; by default the axes' current x and y limits.
    z : float
    color, alpha
        Its fill.

    Attributes
    ----------
    patch : mpl_toolkits.mplot3d.art3d.Poly3DCollection
        The rectangle.
    corners : array, shape (4, 3)
        Its corners now, counter-clockwise from (x low, y low).
    """

    def __init__(self, ax, xlim=None, ylim=None, z: float = 0.0, color="tab:olive", alpha: float = 0.12):
        self.ax = ax
        self.z = number(z, "z")
        self.patch = Poly3DCollection([[(0, 0, self.z)] * 4], facecolor=to_rgba(color, alpha), edgecolor="none")
        ax.add_collection3d(self.patch, autolim=False)
        self.set_limits(xlim, ylim)

    @property
    def artists(self):
        """The ground's matplotlib artists (for ``FuncAnimation``)."""
        return [self.patch]

    def set_limits(self, xlim=None, ylim=None):
        """Span ``xlim`` x ``ylim`` (by default the axes' limits now); returns :attr:`artists`."""
        x0, x1 = self.ax.get_xlim() if xlim is None else xlim
        y0, y1 = self.ax.get_ylim() if ylim is None else ylim
        z = self.z
        self.corners = np.array([(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)], dtype=float)
        self.patch.set_verts([self.corners])
        return self.artists


def plot_ground(ax=None, xlim=None, ylim=None, z: float = 0.0, color="tab:olive", alpha: float = 0.12):
    """A light rectangle of the plane ``z`` (the ground), by default over the
    axes' current x and y limits; returns ``ax`` (a new one from
    :func:`make_3d_axes` when None). :class:`GroundArtist` draws one that moves."""
    if ax is None:
        ax = make_3d_axes()
    GroundArtist(ax, xlim, ylim, z=z, color=color, alpha=alpha)
    return ax
