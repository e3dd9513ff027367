"""Drawing a :class:`~robotics1.transmission.GearTrain` in the plane.

The gears stand in a row, each meshing the next; each one has teeth and a
coloured spoke, so that a turn (and its sense) is visible in an animation.
Radii are drawn to scale, except that a gear smaller than ``min_fraction`` of
the largest is enlarged to stay visible; its label then says by how much.
"""

from __future__ import annotations

import numpy as np
import matplotlib.pyplot as plt
from matplotlib.patches import Circle, Polygon

from ..rotations import rot_z

__all__ = ["GearTrainArtist", "plot_gear_train"]


def _gear_outline(radius, teeth, depth, samples_per_tooth=8):
    phi = np.linspace(0.0, 2 * np.pi, teeth * samples_per_tooth, endpoint=False)
    square = (np.sin(teeth * phi) > 0).astype(float)
    rho = radius - depth / 2 + depth * square
    return np.column_stack([rho * np.cos(phi), rho * np.sin(phi)])


class GearTrainArtist:
    """The gears of ``train`` on ``ax``; :meth:`set_angles` turns them.

    Attributes
    ----------
    bodies : list of matplotlib polygons
        The toothed outline of each gear.
    spokes : list of matplotlib lines
        The coloured spoke of each gear (shows the turn).
    labels : list of matplotlib annotations
        The label of each gear: below it, or, for an end gear beside a
        larger one, outside the train level with its axle (not on a gear).
    centers : array, shape (n, 2)
    drawn, scale : arrays, shape (n,)
        The drawn radii and their enlargement over the true ones.

    Parameters
    ----------
    ax : matplotlib Axes
    train : robotics1.transmission.GearTrain
    labels : sequence of str, optional
        One label per gear (default: its name and radius).
    min_fraction : float
        A gear drawn smaller than this fraction of the largest radius is
        enlarged to it (and its label says so). Default 0.1.
    unit : str
        Unit of the radii, for the labels.
    axle_labels : dict, optional
        Extra text at a gear's axle, e.g. ``{"encoder": "encoder"}``.
    fontsize : float
        Size of the labels, in points. Default 9.
    """

    colors = ("tab:red", "tab:blue", "tab:green", "tab:purple", "tab:orange")

    def __init__(self, ax, train, labels=None, min_fraction=0.1, unit="cm", axle_labels=None,
                 fontsize=9.0):
        self.train = train
        self.ax = ax
        radii = np.array([float(r) for r in train.radii])
        floor = min_fraction * radii.max()
        self.drawn = np.maximum(radii, floor)
        self.scale = self.drawn / radii
        depth = 0.06 * self.drawn.max()
        x = [0.0]
        for i in range(1, len(radii)):
            x.append(x[-1] + self.drawn[i - 1] + self.drawn[i] - depth / 2)
        self.centers = np.column_stack([x, np.zeros(len(x))])
        self.teeth = [max(8, int(round(2 * np.pi * r / (2.2 * depth)))) for r in self.drawn]
        # Offset every other gear by half a tooth so the teeth interleave at the meshes.
        self._phase = [0.0 if i % 2 == 0 else np.pi / t for i, t in enumerate(self.teeth)]
        self._outlines = [_gear_outline(r, t, depth) for r, t in zip(self.drawn, self.teeth)]
        self.bodies, self.spokes, self.labels = [], [], []
        last = len(radii) - 1
        for i, (c, outline) in enumerate(zip(self.centers, self._outlines)):
            color = self.colors[i % len(self.colors)]
            body = Polygon(outline + c, closed=True, facecolor=color, alpha=0.25, edgecolor=color, lw=1.2)
            self.ax.add_patch(body)
            self.ax.add_patch(Circle(c, 0.06 * self.drawn[i], color="k"))
            (spoke,) = self.ax.plot([], [], color=color, lw=2.5, solid_capstyle="round")
            self.bodies.append(body)
            self.spokes.append(spoke)
            if labels is not None:
                text = labels[i]
            else:
                text = f"{train.names[i]}\n$r$ = {float(train.radii[i]):g} {unit}"
                if self.scale[i] > 1.0001:
                    text += f"\n(drawn ×{self.scale[i]:.0f})"
            # below the gear, unless it is an end gear beside a larger one (the label would
            # lie on that gear): then outside the train, level with the axle
            beside = i - 1 if i == last else i + 1
            if last > 0 and i in (0, last) and self.drawn[beside] > self.drawn[i]:
                side = -1.0 if i == 0 else 1.0
                self.labels.append(self.ax.annotate(
                    text, (c[0] + side * (self.drawn[i] + depth), c[1]), ha="right" if i == 0 else "left",
                    va="center", fontsize=fontsize))
            else:
                self.labels.append(self.ax.annotate(text, (c[0], -self.drawn[i] - depth), ha="center",
                                                    va="top", fontsize=fontsize))
            if axle_labels and train.names[i] in axle_labels:
                self.ax.annotate(axle_labels[train.names[i]], c, xytext=(c[0], self.drawn[i] + 2 * depth),
                                 ha="center", fontsize=fontsize,
                                 arrowprops=dict(arrowstyle="->", color="0.3"))
        self.ax.set_aspect("equal")
        self.ax.set_xlim(self.centers[0, 0] - self.drawn[0] - 2 * depth,
                         self.centers[-1, 0] + self.drawn[-1] + 2 * depth)
        self.ax.set_ylim(-self.drawn.max() - 6 * depth, self.drawn.max() + 4 * depth)
        self.ax.axis("off")
        self.set_angles(np.zeros(len(radii)))

    def set_angles(self, angles):
        """Turn gear i to ``angles[i]`` [rad] (counter-clockwise positive)."""
        angles = np.asarray(angles, dtype=float)
        if angles.shape != (len(self.centers),):
            raise ValueError(f"Expected {len(self.centers)} angles, one per gear, got shape {angles.shape}.")
        for i, a in enumerate(angles):
            rot = rot_z(a + self._phase[i])[:2, :2]       # a turn in the plane of the sheet
            self.bodies[i].set_xy(self._outlines[i] @ rot.T + self.centers[i])
            tip = self.centers[i] + 0.8 * self.drawn[i] * rot[:, 0]
            self.spokes[i].set_data([self.centers[i, 0], tip[0]], [self.centers[i, 1], tip[1]])
        return self.bodies + self.spokes

    def angles_for(self, link_angle):
        """The angle of every gear when the last one (the link) has turned ``link_angle``."""
        last = len(self.centers) - 1
        return np.array([float(self.train.ratio(i, last)) * link_angle for i in range(last + 1)])


def plot_gear_train(train, angles=None, ax=None, **kwargs):
    """Draw ``train`` at ``angles`` (all zero by default); returns the axes
    (a new one when ``ax`` is None)."""
    if ax is None:
        ax = plt.figure(figsize=(6, 3.6)).add_subplot()
    artist = GearTrainArtist(ax, train, **kwargs)
    if angles is not None:
        artist.set_angles(angles)
    return artist.ax
