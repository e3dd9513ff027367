r"""Drawing serial robots from their DH model, in 2D (a plane) and in 3D.

Everything is computed by :meth:`robotics1.dh.DHChain.transforms`; nothing
here knows a particular robot.

* links: segments between consecutive frame origins
  :math:`O_0, O_1, \dots, O_n` and the tool origin :math:`O_e`;
* joints: joint *i* sits at :math:`O_{i-1}` with axis :math:`z_{i-1}`; a
  revolute joint is a circle (2D) or a cylinder about its axis (3D, reusing
  :class:`robotics1.plotting.frames.CylinderArtist`), a prismatic joint a
  sleeve (a rectangle / a box) along its axis, through which the next link
  slides;
* frames: every DH frame :math:`RF_0 \dots RF_n` and the tool frame
  :math:`RF_e` (3D: :class:`~robotics1.plotting.frames.FrameArtist`; 2D: the
  projected axes, an axis normal to the plane drawn as :math:`\odot` when it
  points out of the sheet and :math:`\otimes` when it points into it);
* an optional two-jaw gripper at the tool frame (approach :math:`z_e`, jaws
  sliding along :math:`y_e`).

:class:`RobotArtist2D` / :class:`RobotArtist3D` have ``set_data(q)`` for
animations; :func:`plot_robot_2d` / :func:`plot_robot_3d` take ``ax=None``
and return the axes. :func:`plot_boundary` draws a
:class:`robotics1.workspace.WorkspaceBoundary` with its labelled corners.

Examples
--------
>>> import sympy as sp, matplotlib.pyplot as plt
>>> from robotics1.dh import DHChain
>>> chain = DHChain([(-sp.pi/2, 0, 0, 0, "P"), (-sp.pi/2, 0, 0, -sp.pi/2, "P"), (0, 0.5, 0, 0, "R")],
...                 base=[[0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 0], [0, 0, 0, 1]],
...                 tool=[[0, 0, 1, 0], [0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 0, 1]])
>>> ax = plot_robot_2d(chain, [1.0, 1.0, -0.5])
>>> art = RobotArtist2D(ax, chain, [0.5, 0.5, 0.0])
>>> len(art.set_data([1.0, 0.8, -1.0])) > 10
True
>>> art.out_of_plane()
{'0': 'x', '1': 'x', '2': 'z', '3': 'z', 'e': 'x'}
>>> plt.close("all")
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Circle, Polygon

from ..validation import choice, number
from .frames import AXIS_COLORS, CylinderArtist, FrameArtist, make_3d_axes, positive_size

__all__ = ["PLANES", "FrameArtist2D", "RobotArtist2D", "plot_robot_2d", "RobotArtist3D", "plot_robot_3d",
           "plot_boundary"]

PLANES = {
    # name: (world direction drawn to the right, world direction drawn up); out of the sheet = right x up
    "xy": (np.array([1.0, 0, 0]), np.array([0, 1.0, 0])),
    "xz": (np.array([1.0, 0, 0]), np.array([0, 0, 1.0])),
    "yz": (np.array([0, 1.0, 0]), np.array([0, 0, 1.0])),
}

# An axis whose projection on the drawing plane is shorter than this fraction
# of its length is drawn as normal to the sheet (a dot or a cross).
NORMAL_TOL = 1e-6

# A workspace corner's label sits this fraction of the region's size out from
# the corner (plot_boundary's default label_distance): clear of the corner's dot.
LABEL_DISTANCE = 0.05

LINK_COLOR = "0.25"
JOINT_COLOR = "tab:orange"
GRIPPER_COLOR = "0.15"


def _numeric_poses(chain, q):
    if chain.has_free_symbols:
        raise ValueError(f"Expected a chain with numeric parameters to draw, got free symbols in {chain!r}; "
                         "substitute them first (chain.subs({...})).")
    return [np.array(np.asarray(T, dtype=float)) for T in chain.transforms(list(q))]


def _labels(chain, labels):
    if labels is None:
        return [str(i) for i in range(chain.n + 1)] + ["e"]
    labels = list(labels)
    if len(labels) != chain.n + 2:
        raise ValueError(f"Expected {chain.n + 2} frame labels (RF_0..RF_n, RF_e), got {len(labels)}.")
    return labels


def _shown(labels, frames):
    if frames is True:
        return list(labels)
    if frames is False or frames is None:
        return []
    frames = [str(f) for f in frames]
    unknown = [f for f in frames if f not in labels]
    if unknown:
        raise ValueError(f"Expected frame labels among {labels}, got {unknown}.")
    return frames


def _gripper_local(width, depth):
    """Gripper polyline in the tool frame: (y, z) pairs; centre P at the origin,
    palm behind it along -z_e, jaws either side along y_e, pointing along z_e."""
    w, h = width / 2, depth / 2
    jaw = [(-w, h), (-w, -h), (w, -h), (w, h)]
    wrist = [(0.0, -h), (0.0, -2 * h)]
    return np.array(jaw), np.array(wrist)


# ====================================================================== 2D
class FrameArtist2D:
    """A reference frame drawn on a plane, movable with :meth:`set_data`.

    Each axis is drawn projected on the plane; an axis normal to it (its
    projection shorter than ``NORMAL_TOL`` of its length) is drawn as
    :math:`\\odot` when it points out of the sheet and :math:`\\otimes` when it
    points into it.

    Parameters
    ----------
    ax : matplotlib axes (2D)
    name : str
        The frame's label, used as the axes' subscript (``x_name``).
    e1, e2 : arrays, shape (3,)
        The world directions drawn to the right and up.
    length : float
        Drawn length of an axis.
    fontsize, zorder : float
    label_side : float
        How far each in-plane axis's label sits to the left of the axis
        (data units, seen from its origin): 0 puts it on the axis's line
        past the tip; a little more keeps it off a link drawn along the axis.

    Attributes
    ----------
    name : str
    lines : list of 3 matplotlib lines
        The projected x, y and z axes (also :meth:`axis_line`).
    texts : list of 3 matplotlib texts
        Their labels (also :meth:`axis_label`).
    dots, marks : lists of 3 matplotlib lines
        The circle and the dot/cross of an axis normal to the sheet.
    """

    def __init__(self, ax, name: str, e1, e2, length: float, fontsize: float = 9.0, zorder: float = 7,
                 label_side: float = 0.0):
        self.name = str(name)
        self.label_side = number(label_side, "label_side")
        self.e1, self.e2 = np.asarray(e1, dtype=float), np.asarray(e2, dtype=float)
        self.normal = np.cross(self.e1, self.e2)
        self.length = positive_size(length, "length")
        z = zorder
        self.lines = [ax.plot([], [], "-", color=c, lw=1.6, zorder=z)[0] for c in AXIS_COLORS]
        self.texts = [ax.text(0, 0, f"${a}_{{{self.name}}}$", color=c, fontsize=fontsize, ha="center",
                              va="center", zorder=z + 1) for a, c in zip("xyz", AXIS_COLORS)]
        self.dots = [ax.plot([], [], "o", mfc="white", mec=c, ms=7, mew=1.4, zorder=z)[0] for c in AXIS_COLORS]
        self.marks = [ax.plot([], [], ".", color=c, ms=4, zorder=z + 1)[0] for c in AXIS_COLORS]

    @property
    def artists(self):
        """Every matplotlib artist of the frame."""
        return [*self.lines, *self.texts, *self.dots, *self.marks]

    def axis_line(self, axis: str):
        """The line drawn for ``axis`` ("x", "y" or "z")."""
        return self.lines["xyz".index(choice(axis, "axis", ("x", "y", "z")))]

    def axis_label(self, axis: str):
        """The label of ``axis`` ("x", "y" or "z")."""
        return self.texts["xyz".index(choice(axis, "axis", ("x", "y", "z")))]

    def _p(self, v):
        return np.array([v @ self.e1, v @ self.e2])

    def set_data(self, T):
        """Move the frame to the pose ``T`` (4x4 float array); returns :attr:`artists`."""
        o = self._p(T[:3, 3])
        for k in range(3):
            a3 = T[:3, k]
            a2 = self._p(a3)
            if np.linalg.norm(a2) < NORMAL_TOL:
                out = float(a3 @ self.normal) > 0
                self.lines[k].set_data([], [])
                self.dots[k].set_data([o[0]], [o[1]])
                self.marks[k].set_data([o[0]], [o[1]])
                self.marks[k].set_marker("." if out else "x")
                self.marks[k].set_markersize(4 if out else 5)
                self.texts[k].set_position(o + self.length * np.array([-0.35, -0.35]))
            else:
                tip = o + self.length * a2
                self.lines[k].set_data([o[0], tip[0]], [o[1], tip[1]])
                self.dots[k].set_data([], [])
                self.marks[k].set_data([], [])
                left = np.array([-a2[1], a2[0]]) / np.linalg.norm(a2)
                self.texts[k].set_position(o + 1.3 * self.length * a2 + self.label_side * left)
        return self.artists


class RobotArtist2D:
    """A DH chain drawn on a plane, movable with :meth:`set_data`.

    Parameters
    ----------
    ax : matplotlib axes (2D)
    chain : robotics1.dh.DHChain
        Numeric parameters (``chain.subs`` the symbols first).
    q : sequence of n joint values
    plane : {"xy", "xz", "yz"}
        The world plane drawn (the first name drawn to the right).
    frames : bool or list of str
        Draw every DH frame and the tool frame (True), none (False), or
        those whose labels are listed (e.g. ``["0", "1", "2", "3"]``).
    frame_length : float
        Drawn length of a frame axis.
    joint_size : float
        Diameter of a revolute joint, width of a prismatic sleeve.
    labels : list of n + 2 str, optional
        Frame names (default ``0, 1, ..., n, e``), used as subscripts.
    gripper : (width, depth) or None
        Two-jaw gripper at the tool frame.
    world : bool
        Also draw the world frame (the identity) labelled ``w``, with axes
        ``world_length`` long (default 0.7 ``frame_length``, so that it stays
        apart from a DH frame at the same origin).
    fontsize : float
    label_side : float
        Each frame's in-plane axis labels that far to the left of their axis
        (:class:`FrameArtist2D`), e.g. off the links drawn along the axes.

    Attributes
    ----------
    frames : dict of str to FrameArtist2D
        The drawn frames by label (``"0"``, ..., ``"e"``, and ``"w"`` for the world frame).
    link_line, point : matplotlib lines
        The links and the tool point.
    joint_patches : list of matplotlib patches
        One per joint (a circle or a sleeve).
    gripper : pair of matplotlib lines, or None
    poses : list of arrays (4, 4)
        The poses drawn now (:meth:`robotics1.dh.DHChain.transforms`).
    """

    def __init__(self, ax, chain, q, plane: str = "xy", frames: bool = True, frame_length: float = 0.25,
                 joint_size: float = 0.12, labels=None, gripper=None, world: bool = False,
                 fontsize: float = 9.0, link_color=LINK_COLOR, joint_color=JOINT_COLOR, zorder: float = 3,
                 world_length: float | None = None, label_side: float = 0.0):
        if plane not in PLANES:
            raise ValueError(f"Expected plane to be one of {sorted(PLANES)}, got {plane!r}.")
        self.ax, self.chain, self.plane = ax, chain, plane
        self.e1, self.e2 = PLANES[plane]
        self.normal = np.cross(self.e1, self.e2)
        self.frame_length = positive_size(frame_length, "frame_length")
        self.joint_size = positive_size(joint_size, "joint_size")
        self.labels = _labels(chain, labels)
        self.show_frames = frames
        self.fontsize = fontsize
        z = zorder
        self.link_line, = ax.plot([], [], "-", color=link_color, lw=3.5, solid_capstyle="round", zorder=z)
        self.joint_patches = []
        for kind in chain.joints:
            if kind == "revolute":
                patch = Circle((0, 0), self.joint_size / 2, facecolor="white", edgecolor=joint_color,
                               lw=2, zorder=z + 1)
            else:
                patch = Polygon(np.zeros((4, 2)), closed=True, facecolor=joint_color, edgecolor="0.2",
                                alpha=0.8, lw=1, zorder=z + 1)
            ax.add_patch(patch)
            self.joint_patches.append(patch)
        self.gripper = None
        if gripper is not None:
            width, depth = (positive_size(v, "gripper size") for v in gripper)
            self._jaw, self._wrist = _gripper_local(width, depth)
            self.gripper = (ax.plot([], [], "-", color=GRIPPER_COLOR, lw=2.5, zorder=z + 2)[0],
                            ax.plot([], [], "-", color=GRIPPER_COLOR, lw=2.5, zorder=z + 2)[0])
        self.point, = ax.plot([], [], "o", color="k", ms=3.5, zorder=z + 3)
        shown = _shown(self.labels, frames) + (["w"] if world else [])
        self.world_length = self.frame_length * 0.7 if world_length is None else positive_size(world_length,
                                                                                                "world_length")
        self.frames = {name: FrameArtist2D(ax, name, self.e1, self.e2,
                                           self.world_length if name == "w" else self.frame_length,
                                           fontsize=fontsize, zorder=z + 4, label_side=label_side)
                       for name in shown}
        ax.set_aspect("equal")
        self.set_data(q)

    # projection
    def _p(self, v):
        return np.array([v @ self.e1, v @ self.e2])

    @property
    def artists(self):
        """Every matplotlib artist of the drawing (for ``FuncAnimation``)."""
        out = [self.link_line, *self.joint_patches, self.point]
        if self.gripper is not None:
            out += list(self.gripper)
        for frame in self.frames.values():
            out += frame.artists
        return out

    def set_data(self, q):
        """Redraw at joint values ``q``; returns :attr:`artists`."""
        poses = _numeric_poses(self.chain, q)
        self.poses = poses
        origins = np.array([self._p(T[:3, 3]) for T in poses])
        self.link_line.set_data(origins[:, 0], origins[:, 1])
        for i, patch in enumerate(self.joint_patches):
            T = poses[i]  # joint i+1 sits at O_i with axis z_i
            o = self._p(T[:3, 3])
            if isinstance(patch, Circle):
                patch.center = tuple(o)
            else:
                axis = self._p(T[:3, 2])
                n = np.linalg.norm(axis)
                axis = axis / n if n > NORMAL_TOL else np.array([1.0, 0.0])
                side = np.array([-axis[1], axis[0]])
                length, width = 1.6 * self.joint_size, self.joint_size
                c = o + 0.5 * length * axis
                patch.set_xy([c + sa * 0.5 * length * axis + sb * 0.5 * width * side
                              for sa, sb in ((-1, -1), (1, -1), (1, 1), (-1, 1))])
        Te = poses[-1]
        pe = self._p(Te[:3, 3])
        self.point.set_data([pe[0]], [pe[1]])
        if self.gripper is not None:
            y, zz = self._p(Te[:3, 1]), self._p(Te[:3, 2])
            for line, local in zip(self.gripper, (self._jaw, self._wrist)):
                pts = np.array([pe + a * y + b * zz for a, b in local])
                line.set_data(pts[:, 0], pts[:, 1])
        frame_poses = dict(zip(self.labels, poses))
        frame_poses["w"] = np.eye(4)
        for name, frame in self.frames.items():
            frame.set_data(frame_poses[name])
        return self.artists

    def out_of_plane(self, tol: float = NORMAL_TOL) -> dict:
        """For each drawn DH/tool frame, which of its axes is normal to the
        plane, as ``{label: "x"/"y"/"z"}`` (with a minus sign, e.g. ``"-z"``,
        when it points *into* the sheet)."""
        out = {}
        for name, T in zip(self.labels, self.poses):
            for k, a in enumerate("xyz"):
                if np.linalg.norm(self._p(T[:3, k])) < tol:
                    out[name] = a if T[:3, k] @ self.normal > 0 else "-" + a
        return out


def plot_robot_2d(chain, q, ax=None, figsize=(5, 4), **kwargs):
    """Draw ``chain`` at ``q`` on a plane (see :class:`RobotArtist2D`) and return ``ax``."""
    if ax is None:
        _, ax = plt.subplots(figsize=figsize)
    RobotArtist2D(ax, chain, q, **kwargs)
    ax.autoscale_view()
    return ax


# ====================================================================== 3D
def _box_faces(length, width):
    """A box along the local z (0..length), square section ``width``."""
    w = width / 2
    c = np.array([[-w, -w], [w, -w], [w, w], [-w, w]])
    bottom = np.column_stack([c, np.zeros(4)])
    top = np.column_stack([c, np.full(4, length)])
    faces = [bottom, top]
    for k in range(4):
        j = (k + 1) % 4
        faces.append(np.array([bottom[k], bottom[j], top[j], top[k]]))
    return faces


class RobotArtist3D:
    """A DH chain drawn in a 3D axes, movable with :meth:`set_data`.

    Revolute joints are cylinders about :math:`z_{i-1}`
    (:class:`~robotics1.plotting.frames.CylinderArtist`), prismatic joints
    boxes along :math:`z_{i-1}`; frames are
    :class:`~robotics1.plotting.frames.FrameArtist`. Parameters as
    :class:`RobotArtist2D` (no ``plane``).

    Attributes
    ----------
    frames : dict of str to FrameArtist
        The drawn frames by label (``"0"``, ..., ``"e"``; when two poses
        share a label, the first of them).
    link_line : matplotlib line
    joints : list
        One per joint: a CylinderArtist (revolute) or a 3D polygon collection (prismatic).
    gripper : pair of matplotlib lines, or None
    poses : list of arrays (4, 4)
    """

    def __init__(self, ax, chain, q, frames: bool = True, frame_length: float = 0.3,
                 joint_size: float = 0.12, labels=None, gripper=None, fontsize: float = 9.0,
                 link_color=LINK_COLOR, joint_color=JOINT_COLOR):
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection

        if getattr(ax, "name", None) != "3d":
            raise ValueError(f"Expected a 3D axes (projection='3d'), got {type(ax).__name__}.")
        self.ax, self.chain = ax, chain
        self.joint_size = positive_size(joint_size, "joint_size")
        self.labels = _labels(chain, labels)
        self.link_line, = ax.plot([], [], [], "-", color=link_color, lw=3.5, solid_capstyle="round")
        self.joints = []
        self._box = _box_faces(1.6 * self.joint_size, self.joint_size)
        for kind in chain.joints:
            if kind == "revolute":
                self.joints.append(CylinderArtist(ax, radius=self.joint_size / 2, height=1.4 * self.joint_size,
                                                  color=joint_color, alpha=0.6, mark_color=None))
            else:
                box = Poly3DCollection(self._box, facecolor=joint_color, edgecolor="0.2", alpha=0.5,
                                       linewidths=0.5)
                ax.add_collection3d(box, autolim=False)
                self.joints.append(box)
        self.gripper = None
        if gripper is not None:
            width, depth = (positive_size(v, "gripper size") for v in gripper)
            self._jaw, self._wrist = _gripper_local(width, depth)
            self.gripper = (ax.plot([], [], [], "-", color=GRIPPER_COLOR, lw=2.5)[0],
                            ax.plot([], [], [], "-", color=GRIPPER_COLOR, lw=2.5)[0])
        shown = _shown(self.labels, frames)
        # one artist per drawn pose (two poses may share a label, e.g. RF_e = RF_4);
        # frames names them by label (the first pose with that label)
        self._drawn = [(k, FrameArtist(ax, length=frame_length, label=name, fontsize=fontsize, linewidth=1.6))
                       for k, name in enumerate(self.labels) if name in shown]
        self.frames = {}
        for k, artist in self._drawn:
            self.frames.setdefault(self.labels[k], artist)
        self.set_data(q)

    @property
    def artists(self):
        """Every matplotlib artist of the drawing (for ``FuncAnimation``)."""
        out = [self.link_line]
        for j in self.joints:
            out += j.artists if isinstance(j, CylinderArtist) else [j]
        if self.gripper is not None:
            out += list(self.gripper)
        for _, f in self._drawn:
            out += f.artists
        return out

    def set_data(self, q):
        """Redraw at joint values ``q``; returns :attr:`artists`."""
        poses = _numeric_poses(self.chain, q)
        self.poses = poses
        O = np.array([T[:3, 3] for T in poses])
        self.link_line.set_data_3d(O[:, 0], O[:, 1], O[:, 2])
        for i, j in enumerate(self.joints):
            T = poses[i]
            if isinstance(j, CylinderArtist):
                j.set_data(T)
            else:
                R, o = T[:3, :3], T[:3, 3]
                j.set_verts([f @ R.T + o for f in self._box])
        Te = poses[-1]
        if self.gripper is not None:
            y, zz, pe = Te[:3, 1], Te[:3, 2], Te[:3, 3]
            for line, local in zip(self.gripper, (self._jaw, self._wrist)):
                pts = np.array([pe + a * y + b * zz for a, b in local])
                line.set_data_3d(pts[:, 0], pts[:, 1], pts[:, 2])
        for k, f in self._drawn:
            f.set_data(poses[k])
        return self.artists


def plot_robot_3d(chain, q, ax=None, limits=None, **kwargs):
    """Draw ``chain`` at ``q`` in 3D (see :class:`RobotArtist3D`) and return ``ax``;
    ``ax=None`` makes one with :func:`~robotics1.plotting.frames.make_3d_axes`."""
    if ax is None:
        ax = make_3d_axes(limits=limits)
    RobotArtist3D(ax, chain, q, **kwargs)
    return ax


# =============================================================== workspace
def plot_boundary(boundary, ax=None, labels: bool = True, prefix: str = "P", fill: bool = True,
                  color="tab:olive", n_arc: int = 80, fontsize: float = 9.0, centers: bool = False,
                  label_distance=LABEL_DISTANCE):
    """Draw a :class:`robotics1.workspace.WorkspaceBoundary` (numeric) and
    return ``ax``: the filled region, segments solid, arcs dashed-free in a
    second colour, and its corners labelled ``P1, P2, ...`` in order.

    ``centers=True`` also marks the arcs' centres (the rectangle corners).
    Each corner's label sits outward from the region's middle, at
    ``label_distance`` times the region's size from the corner; a mapping
    ``{k: distance}`` moves the labels of the corners ``P_k`` it names (the
    others keep ``LABEL_DISTANCE``), e.g. off a robot drawn at a corner."""
    if ax is None:
        _, ax = plt.subplots(figsize=(5, 4))
    W = boundary.evalf()
    poly = W.polyline(n_arc)
    if fill:
        ax.fill(poly[:, 0], poly[:, 1], color=color, alpha=0.25, lw=0, zorder=1)
    for p in W.pieces:
        pts = p.points(n_arc if p.kind == "arc" else 2)
        ax.plot(pts[:, 0], pts[:, 1], "-", color="tab:brown" if p.kind == "arc" else "k", lw=1.6, zorder=2)
        if centers and p.kind == "arc":
            ax.plot(*p.center, "+", color="tab:brown", ms=7, zorder=2)
    if labels:
        V = np.array(W.vertices)
        distance = _label_distances(label_distance, len(V))
        mid = poly[:-1].mean(axis=0)
        span = np.ptp(poly, axis=0).max()
        for k, v in enumerate(V, start=1):
            # outward from the middle (a corner at the middle itself, only in a
            # degenerate region, keeps d = 0 and its label on the corner)
            d, n = v - mid, np.linalg.norm(v - mid)
            d = d / n if n > 0 else d
            ax.plot(*v, "o", color="k", ms=3.5, zorder=3)
            ax.annotate(f"${prefix}_{{{k}}}$", v, xytext=v + distance[k] * span * d, fontsize=fontsize,
                        ha="center", va="center", zorder=3)
    ax.set_aspect("equal")
    return ax


def _label_distances(label_distance, n: int) -> dict:
    """``{k: distance}`` for the corners 1..n of :func:`plot_boundary`."""
    default = LABEL_DISTANCE
    if isinstance(label_distance, dict):
        unknown = [k for k in label_distance if k not in range(1, n + 1)]
        if unknown:
            raise ValueError(f"Expected label_distance to name corners among 1..{n}, got {unknown}.")
        given = {k: positive_size(v, f"label_distance[{k}]") for k, v in label_distance.items()}
    else:
        default, given = positive_size(label_distance, "label_distance"), {}
    return {k: given.get(k, default) for k in range(1, n + 1)}
