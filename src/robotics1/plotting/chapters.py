"""The figures and animations of the book's chapters, one function each.

Each function draws one figure (and returns it, or the axes it drew on) or
builds one animation (and returns its
:class:`~robotics1.plotting.animation.EmbeddedAnimation`, with the artists a
chapter asserts the last frame on), from the data and results that the
chapter computed: no number of the exam is typed here. Captions, labels and
alt texts of a figure stay in the chapter (its cell metadata); what is here
is the set-up that keeps every label legible and off the bodies. They are
built from the generic artists of :mod:`~robotics1.plotting.frames`,
:mod:`~robotics1.plotting.robots` and :mod:`~robotics1.plotting.gears`.

- Exercise 1: :func:`orientations_figure`, :func:`moving_frame_animation`,
  :func:`inverse_sweep_figure`;
- Exercise 2: :func:`rolling_animation`, :func:`cylinder_sweeps_figure`;
- Exercise 3: :func:`ppr_robot_figure`, :func:`workspace_trace_animation`;
- Exercise 4: :func:`link_acceleration_figure`;
- Exercise 5: :func:`ws1_cylinders_figure`, :func:`inverse_classes_figure`,
  :func:`rppr_path_animation`, :func:`plot_rppr_case`.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.animation import FuncAnimation
from matplotlib.transforms import offset_copy

from ..transforms import position_of, rotation_of
from .animation import to_html
from .frames import CylinderArtist, FrameArtist, GroundArtist, make_3d_axes, plot_frame, plot_ground
from .robots import RobotArtist2D, RobotArtist3D, plot_boundary

__all__ = ["GREY", "orientations_figure", "moving_frame_animation", "inverse_sweep_figure",
           "rolling_animation", "cylinder_sweeps_figure", "ppr_robot_figure", "workspace_trace_animation",
           "link_acceleration_figure", "ws1_cylinders_figure", "inverse_classes_figure",
           "rppr_path_animation", "plot_rppr_case"]

#: The colour of the world frame's three axes where it is only a reference.
GREY = ("0.55", "0.55", "0.55")


def _unwrapped(y):
    """``y`` with a NaN where an angle wraps from pi to -pi (so the line breaks there)."""
    y = np.array(y, dtype=float)
    y[1:][np.abs(np.diff(y)) > np.pi] = np.nan
    return y


# ---------------------------------------------------------------- Exercise 1

def orientations_figure(panels, axis=None, figsize=(7.0, 3.6)):
    """Orientations side by side, each with the world frame in grey (Fig. E1.1).

    ``panels`` is a sequence of ``(R, name, note)``: the rotation matrix of
    frame ``RF_name`` in ``RF_w`` and the text after its name in the
    panel's title. ``axis``, a unit vector, is drawn dashed through the origin
    of the last panel and labelled ``r``. Seen from (-x, -y), so that no axis
    of these frames points at the reader. Returns the figure.

    >>> fig = orientations_figure([(np.eye(3), "i", "rest")], axis=(0, 0, 1))
    >>> [ax.get_title() for ax in fig.axes]
    ['$RF_i$: rest']
    >>> plt.close(fig)
    """
    fig = plt.figure(figsize=figsize)
    for k, (R, name, note) in enumerate(panels):
        ax = make_3d_axes(fig.add_subplot(1, len(panels), k + 1, projection="3d"),
                          limits=1.15, elev=22, azim=-120)
        ax.set(xticks=[-1, 0, 1], yticks=[-1, 0, 1], zticks=[-1, 0, 1])
        ax.tick_params(labelsize=11, pad=0)
        for a in (ax.xaxis, ax.yaxis, ax.zaxis):
            a.label.set_fontsize(12)
        plot_frame(np.eye(3), ax=ax, label="w", colors=GREY, linewidth=1.2, fontsize=12)
        plot_frame(R, ax=ax, label=name, linewidth=2.5, fontsize=13)
        ax.set_title(f"$RF_{name}$: {note}", fontsize=12)
    if axis is not None:
        axis = np.asarray(axis, dtype=float)
        ax.plot(*np.outer([-1.15, 1.15], axis).T, "k--", lw=1)
        ax.text(*(-1.2 * axis), r"$\boldsymbol{r}$", fontsize=13)
    fig.tight_layout()
    return fig


def moving_frame_animation(path, reference, captions, axes, alt: str, interval: int = 80):
    """A frame ``RF_b`` turning along ``path`` (rotation matrices), in a light 3D scene.

    The scene has no panes or ticks; ``RF_w`` (grey) and ``RF_reference``
    (thin, ``reference`` = ``(R, name)``) are drawn once, ``RF_b`` bold at
    each frame, with ``captions[k]`` below the scene. ``axes`` is the dashed
    rotation axis through the origin, in the world: one vector for the whole
    animation, or one per frame. Returns ``(animation, moving)``: the
    :class:`~robotics1.plotting.animation.EmbeddedAnimation` and the
    :class:`~robotics1.plotting.frames.FrameArtist` of ``RF_b`` (at the
    last frame once rendered).

    >>> R = [np.eye(3), np.eye(3)]
    >>> anim, moving = moving_frame_animation(R, (np.eye(3), "i"), ["a", "b"], (0, 0, 1), alt="x")
    >>> anim.n_frames, np.allclose(moving.T[:3, :3], np.eye(3))
    (2, True)
    """
    path = [np.asarray(R, dtype=float) for R in path]
    if len(captions) != len(path):
        raise ValueError(f"Expected one caption per frame ({len(path)}), got {len(captions)}.")
    axes = np.asarray(axes, dtype=float)
    fig = plt.figure(figsize=(4.4, 3.6), dpi=80)
    ax = make_3d_axes(fig.add_subplot(projection="3d"), limits=1.0, elev=22, azim=-55, zoom=1.35)
    ax.set_axis_off()
    fig.subplots_adjust(left=0, right=1, bottom=0, top=1)
    plot_frame(np.eye(3), ax=ax, label="w", colors=GREY, linewidth=1.0, fontsize=10)
    plot_frame(reference[0], ax=ax, label=reference[1], linewidth=0.8, fontsize=10)
    if axes.ndim == 1:
        axis_line = ax.plot(*np.outer([-1.1, 1.1], axes).T, "k--", lw=1)[0]
    else:
        axis_line = ax.plot([0, 0], [0, 0], [0, 0], "k--", lw=1)[0]
    caption = fig.text(0.03, 0.04, "", fontsize=11)  # below the scene
    moving = FrameArtist(ax, path[0], length=1.0, label="b", linewidth=2.5, fontsize=12)

    def update(k):
        if axes.ndim == 2:
            axis_line.set_data_3d(*np.outer([-1.1, 1.1], axes[k]).T)
        caption.set_text(captions[k])
        return [axis_line, caption, *moving.set_data(path[k])]

    anim = FuncAnimation(fig, update, frames=len(path), interval=interval, blit=False)
    return to_html(anim, alt=alt), moving


def inverse_sweep_figure(middle, branches, mark):
    """What a sweep of the middle angle does to a proper Euler sequence's inverse (Fig. E1.2).

    Top: the regularity measure against the middle angle, ``|sin|`` for the
    proper Euler sequences and ``|cos|`` for the Tait-Bryan ones, with their
    singular values marked. Bottom: the two solutions ``branches`` (shape
    ``(2, len(middle), 3)``, NaN where there is no pair) against ``middle``,
    each angle's line broken where it wraps, and the point ``(mark, mark)``
    (the exam's middle angle). Returns the figure.
    """
    # one above the other: legible at the width of a solution (about 585 px)
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(5.4, 6.2))
    mid = np.linspace(-np.pi, np.pi, 401)
    a1.plot(mid, np.abs(np.sin(mid)), label=r"proper Euler ($iji$): $|\sin|$")
    a1.plot(mid, np.abs(np.cos(mid)), label=r"Tait-Bryan ($ijk$): $|\cos|$")
    a1.plot([-np.pi, 0, np.pi], [0, 0, 0], "o", color="tab:blue")
    a1.plot([-np.pi / 2, np.pi / 2], [0, 0], "o", color="tab:orange")
    a1.set(xlabel="middle angle [rad]", ylabel=r"$\sigma$", ylim=(-0.05, 1.3))
    a1.legend(fontsize=9, loc="upper center", ncol=2)
    for k, (name, color) in enumerate(zip([r"\phi", r"\chi", r"\psi"], ["tab:red", "tab:green", "tab:blue"])):
        a2.plot(middle, _unwrapped(branches[0, :, k]), color=color, label=f"${name}^+$")
        a2.plot(middle, _unwrapped(branches[1, :, k]), color=color, ls="--", label=f"${name}^-$")
    for x in (-np.pi, 0, np.pi):
        a2.axvline(x, color="k", lw=0.6, ls=":")
    a2.plot(mark, mark, "ko", ms=4)
    a2.set(xlabel=r"$\chi$ set by the slider [rad] ($\phi = \phi^+$, $\psi = \psi^+$)",
           ylabel="inverse solutions [rad]")
    a2.legend(fontsize=10, loc="center left", bbox_to_anchor=(1.01, 0.5))
    fig.tight_layout()
    return fig


# ---------------------------------------------------------------- Exercise 2

def rolling_animation(poses, captions, radius: float, height: float, alt: str, interval: int = 120):
    """A cylinder and its frame ``RF_c`` along ``poses`` (4x4), the view following its centre.

    The limits follow the centre (a 0.9 m square of ground), the dashed line
    is the centre's path, ``RF_w`` is drawn unnamed at the origin and
    ``captions[k]`` above the scene. Every text is at least 11 pt (11 px at
    the 72 dpi of the frames). Returns ``(animation, cylinder, frame)``: the
    :class:`~robotics1.plotting.animation.EmbeddedAnimation`, the
    :class:`~robotics1.plotting.frames.CylinderArtist` and the
    :class:`~robotics1.plotting.frames.FrameArtist` of ``RF_c`` (at the last
    pose once rendered).
    """
    poses = [np.asarray(T, dtype=float) for T in poses]
    if len(captions) != len(poses):
        raise ValueError(f"Expected one caption per pose ({len(poses)}), got {len(captions)}.")
    centres = np.array([position_of(T) for T in poses])

    def view(k, half=0.45):
        cx, cy = centres[k, :2]
        return [(cx - half, cx + half), (cy - half, cy + half), (0.0, 0.3)]

    fig = plt.figure(figsize=(5, 4), dpi=72)
    fig.subplots_adjust(0, 0, 1, 1)
    ax = make_3d_axes(fig.add_subplot(projection="3d"), limits=view(0), elev=20, azim=-50)
    # every text at least 11 pt: 11 px at 72 dpi; ticks every 0.5 m
    ax.tick_params(labelsize=11, pad=0)
    for axis in (ax.xaxis, ax.yaxis):
        axis.label.set_fontsize(11)
        axis.labelpad = 6
        axis.set_major_locator(plt.MultipleLocator(0.5))
    ax.set_zticks([])
    ax.set_zlabel("")
    ax.grid(False)                          # lighter frames
    ground = GroundArtist(ax)
    # RF_w unnamed (the box's axes are named): the cylinder rolls over y_w
    FrameArtist(ax, length=0.3, label="w", fontsize=11, names=False, origin_label=True,
                origin_offset=(0, -0.1, 0), clip=True)
    ax.plot(*centres.T, "k--", lw=0.8, axlim_clip=True)
    cylinder = CylinderArtist(ax, radius, height, T=poses[0], alpha=0.45)
    # RF_c longer than the half-height, its labels a little past each tip: off
    # the body but where an axis points at the viewer (a few frames)
    frame_c = FrameArtist(ax, poses[0], length=0.35, label_at=0.44, label="c", fontsize=12)
    caption = fig.text(0.04, 0.94, "", fontsize=12)

    def update(k):
        (x0, x1), (y0, y1), _ = view(k)
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ground.set_limits((x0, x1), (y0, y1))
        caption.set_text(captions[k])
        artists = [*cylinder.set_data(poses[k]), *frame_c.set_data(poses[k])]
        return [*artists, caption]

    anim = FuncAnimation(fig, update, frames=len(poses), interval=interval, blit=False)
    return to_html(anim, alt=alt), cylinder, frame_c


def cylinder_sweeps_figure(pose_with, radius: float, height: float, d: float, pose):
    """What the sliders of the rolling cylinder do, one at a time (Fig. E2.1).

    ``pose_with(name, value)`` is the pose (4x4) with one datum (``"d"``,
    ``"vartheta"``, ``"varphi"``) changed from the exam's; ``pose`` is the
    exam's pose, ``d`` its rolled distance. Top: ``d`` from 0 to 3 m. Middle:
    ``vartheta`` over [-pi, pi), the centre circling ``z_w``. Bottom:
    ``varphi`` over [-pi, pi), ``x_c`` turning about ``z_c``, with the full
    ``RF_c`` at ``pose``. Returns the figure.
    """
    # one panel above the other: shown at its natural width, 9 pt is 12.5 px
    fig = plt.figure(figsize=(6.2, 11))
    grid = fig.add_gridspec(3, 1, height_ratios=[1, 1, 1.1])
    ticks = dict(labelsize=9, pad=0)

    # d from 0 to 3 m: the rolled path, along the direction turned by vartheta.
    ax = make_3d_axes(fig.add_subplot(grid[0], projection="3d"), limits=[(-2.8, 0.6), (-0.3, 2.0), (0, 0.8)],
                      elev=30, azim=-60, zoom=1.35)
    ax.tick_params(**ticks)
    ax.set(xticks=[-2, -1, 0], yticks=[0, 1], zticks=[0, 0.4, 0.8])
    plot_ground(ax)
    FrameArtist(ax, length=(0.5, 0.5, 0.7), label="w", fontsize=10, names=False,
                origin_label=True, origin_offset=(0.1, -0.2, 0))
    for value in np.linspace(0.0, 3.0, 5):
        T = pose_with("d", value)
        CylinderArtist(ax, radius, height, T=T, n_sides=20, alpha=0.35)
        axis = rotation_of(T)[:, 2]                 # z_c: off the near end
        ax.text(*position_of(T) + 0.45 * axis, f"{value:.2f}", fontsize=10, ha="left", va="center")
    ax.set_title(r"$d$ from 0 to 3 m (at $\vartheta = \pi/3$)", fontsize=11)

    # vartheta turns the rolled cylinder about z_w: its centre circles z_w.
    ax = make_3d_axes(fig.add_subplot(grid[1], projection="3d"), limits=[(-2.3, 2.3), (-2.3, 2.3), (0, 0.9)],
                      elev=30, azim=-60, zoom=1.45)
    ax.tick_params(**ticks)
    ax.set(xticks=[-2, -1, 0, 1, 2], yticks=[-2, -1, 0, 1, 2], zticks=[0, 0.4, 0.8])
    plot_ground(ax)
    world = FrameArtist(ax, length=(0.6, 0.6, 0.85), label="w", fontsize=10,
                        origin_label=True, origin_offset=(0, -0.35, 0))
    world.axis_label("z").set_va("bottom")
    a = np.linspace(0, 2 * np.pi, 73)
    rho = np.hypot(height / 2, d)
    ax.plot(rho * np.cos(a), rho * np.sin(a), 0 * a + radius, "k:", lw=0.8)
    for value in np.linspace(-np.pi, np.pi, 7)[:-1]:
        T = pose_with("vartheta", value)
        CylinderArtist(ax, radius, height, T=T, n_sides=20, alpha=0.35)
        # outside the circle, above it on the far side, below on the near side
        out = position_of(T) * [1.3, 1.3, 0]
        far = out @ [np.cos(np.radians(-60)), np.sin(np.radians(-60)), 0] < 0
        ax.text(*out, f"{np.degrees(value):.0f}°", fontsize=10, ha="center", va="bottom" if far else "top")
    ax.set_title(r"$\vartheta$ over $[-\pi, \pi)$: a turn about $z_w$", fontsize=11)

    # varphi spins RF_c about z_c, which stays put: zoom on the cylinder.
    pose = np.asarray(pose, dtype=float)
    o = position_of(pose)
    ax = make_3d_axes(fig.add_subplot(grid[2], projection="3d"),
                      limits=[(o[0] - 0.32, o[0] + 0.32), (o[1] - 0.32, o[1] + 0.32), (0, 0.4)],
                      elev=25, azim=45, zoom=1.2)     # looking nearly along z_c
    ax.tick_params(**ticks)
    ax.set(xticks=[-1.4, -1.2, -1.0], yticks=[0.8, 1.0, 1.2], zticks=[0, 0.2, 0.4])
    plot_ground(ax)
    CylinderArtist(ax, radius, height, T=pose, n_sides=24, alpha=0.2, mark_color=None)
    for value in np.linspace(-np.pi, np.pi, 7)[:-1]:
        T = pose_with("varphi", value)
        tip = position_of(T) + 0.3 * rotation_of(T)[:, 0]
        ax.plot(*np.column_stack([position_of(T), tip]), color="tab:red", lw=1.5)
        ax.text(*(position_of(T) + 0.34 * rotation_of(T)[:, 0]), f"{np.degrees(value):.0f}°",
                color="tab:red", fontsize=10, ha="center", va="center")
    # each label off the body and off the red lines: x_c and z_c drawn longer,
    # y_c (along the 0° line) labelled beside it
    frame = FrameArtist(ax, pose, length=(0.26, 0.2, 0.45), label="c", label_at=(0.31, 0.23, 0.5))
    R = rotation_of(pose)
    frame.axis_label("y").set_position_3d(o + 0.2 * R[:, 1] + 0.07 * R[:, 0])
    ax.set_title(r"$\varphi$ over $[-\pi, \pi)$: $x_c$ turns about $z_c$"
                 "\n" r"(full $RF_c$ at the exam's $\varphi = -90°$)", fontsize=11)
    for ax in fig.axes:      # zoomed boxes reach past their axes: draw them whole
        for artist in [*ax.collections, *ax.lines]:
            artist.set_clip_on(False)
    fig.subplots_adjust(left=0.05, right=0.9, bottom=0.02, top=0.97, hspace=0.22)
    return fig


# ---------------------------------------------------------------- Exercise 3

def ppr_robot_figure(robot, q):
    """The PPR planar robot of Fig. 2 at ``q``, with ``RF_w`` and its joint variables marked.

    ``robot`` is the numeric DH chain (``ppr_robot.dh_chain(L)`` with a
    number ``L``). ``RF_w`` is drawn on top of link 1 (``y_w`` runs along
    it), the joint variables ``q_1``, ``q_2``, ``q_3`` by arrows, ``L`` and
    the gripper centre ``P`` by labels. Returns the axes.
    """
    fig, ax = plt.subplots(figsize=(5, 4))
    art = RobotArtist2D(ax, robot, q, frames=False, world=True, world_length=0.35, gripper=(0.16, 0.12),
                        joint_size=0.1)
    # y_w runs along link 1: draw RF_w on top of the links
    world = art.frames["w"]
    for artist, z in zip([*world.lines, *world.dots, *world.marks], [10] * 3 + [11] * 3 + [12] * 3):
        artist.set_zorder(z)
    for line in world.lines:
        line.set_linewidth(2.2)
    world.axis_label("y").set_position((0.1, 0.3))  # y_w beside link 1
    O = robot.origins(q)                            # O_0, O_1, O_2, O_3, O_e
    arrow = dict(arrowstyle="->", color="tab:purple")
    ax.annotate("", O[1][:2] - [0.15, 0], O[0][:2] - [0.15, 0], arrowprops=arrow)
    ax.text(-0.3, O[1][1] / 2, "$q_1$", color="tab:purple")
    ax.annotate("", O[2][:2] + [0, 0.1], O[1][:2] + [0, 0.1], arrowprops=arrow)
    ax.text(O[2][0] / 2, O[1][1] + 0.15, "$q_2$", color="tab:purple")
    # q3 = 0 with the link along y_w (dotted); positive q3 counter-clockwise
    j3, r = O[2][:2], 0.3                           # the axis of joint 3
    ax.plot([j3[0], j3[0]], [j3[1], j3[1] + 0.4], ":", color="0.4")
    start, end = (j3 + r * np.array([np.cos(a), np.sin(a)]) for a in np.radians([90, 140]))
    ax.annotate("", end, start, arrowprops=arrow | dict(connectionstyle="arc3,rad=0.2", shrinkA=0, shrinkB=0))
    ax.text(j3[0] - 0.38, j3[1] + 0.3, "$q_3$", color="tab:purple")
    mid = (O[2] + O[3]) / 2
    ax.text(mid[0] + 0.05, mid[1] - 0.1, "$L$")
    ax.text(O[3][0] + 0.1, O[3][1] + 0.05, "$P$")
    ax.set(xlim=(-0.4, 2.0), ylim=(-0.4, 1.8), xlabel="$x_w$", ylabel="$y_w$")
    return ax


def workspace_trace_animation(boundary, robot, q_path, path, alt: str, interval: int = 120):
    """The PPR robot at ``q_path[k]`` while its gripper traces ``path[:k + 1]`` over the workspace.

    ``boundary`` (a numeric :class:`~robotics1.workspace.WorkspaceBoundary`) is drawn
    filled with its corners ``P_1 ... P_n`` labelled (those of ``P_1`` and
    ``P_2``, which end the cut's arc, further out: off the gripper and the
    trace); the trace is red. Returns the
    :class:`~robotics1.plotting.animation.EmbeddedAnimation`.
    """
    path = np.asarray(path, dtype=float)
    if len(q_path) != len(path):
        raise ValueError(f"Expected one configuration per point of the path ({len(path)}), got {len(q_path)}.")
    fig, ax = plt.subplots(figsize=(5.5, 4.4), dpi=80)
    plot_boundary(boundary, ax=ax, labels=True, fill=True, color="gold", fontsize=11,
                  label_distance={1: 0.09, 2: 0.07})
    robot_art = RobotArtist2D(ax, robot, q_path[0], frames=False, gripper=(0.12, 0.09), joint_size=0.08)
    trace, = ax.plot([], [], "-", color="tab:red", lw=2, zorder=6)
    ax.set(xlim=(-0.3, 3.4), ylim=(-0.3, 2.8), xlabel="$x_w$", ylabel="$y_w$")

    def frame(k):
        robot_art.set_data(q_path[k])
        trace.set_data(path[:k + 1, 0], path[:k + 1, 1])
        return [*robot_art.artists, trace]

    anim = FuncAnimation(fig, frame, frames=len(path), interval=interval, blit=False)
    return to_html(anim, alt=alt)


# ---------------------------------------------------------------- Exercise 4

def link_acceleration_figure(acceleration, best, J_l_grid, n_grid, J_l: float, n: float, n_star: float):
    """The link acceleration against the link inertia and against the reduction ratio (Fig. E4.1).

    ``acceleration(J_l, n)`` is the acceleration (numpy-vectorised in either
    argument), ``best`` its value at the best ``n`` of each ``J_l`` of
    ``J_l_grid``; the exam's point ``(J_l, n)`` is marked on both panels,
    annotated with the matched inertia (left) and ``n_star`` (right).
    Returns the figure.
    """
    acc = float(acceleration(J_l, n))
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(8, 3.2))
    a1.plot(J_l_grid, acceleration(J_l_grid, n), label=f"$n = {n:g}$")
    a1.plot(J_l_grid, best, "--", label="best $n$ for each $J_l$")
    a1.plot(J_l, acc, "ko")
    a1.annotate(f"$J_l = J_m n^2 = {J_l:.3f}$", (J_l, acc), xytext=(J_l + 0.15, 1.5 * acc),
                arrowprops=dict(arrowstyle="->"))
    a1.set(xlabel="$J_l$ [kg m$^2$]", ylabel=r"$\ddot\theta_l$ [rad/s$^2$]", ylim=(0, 1200))
    a1.legend()
    a2.plot(n_grid, acceleration(J_l, n_grid))
    a2.plot(n, acc, "ko")
    a2.annotate(f"$n^\\star = {n_star:g}$", (n, acc), xytext=(1.5 * n, 0.7 * acc),
                arrowprops=dict(arrowstyle="->"))
    a2.set(xlabel="reduction ratio $n$", ylabel=r"$\ddot\theta_l$ [rad/s$^2$]")
    fig.tight_layout()
    return fig


# ---------------------------------------------------------------- Exercise 5

_MARKERS = {"r_d1": "o", "r_d2": "^", "r_d3": "X", "r_d4": "s"}


def _target_tex(name: str) -> str:
    return "$" + name.replace("r_d", "r_{d") + "}$"


def _rppr_axes(ax, limits, **kwargs):
    # seen across the horizontal slide, the RPPR figures' base axes
    return make_3d_axes(ax=ax, limits=limits, figsize=(6.4, 5.6), labels=("$x_0$", "$y_0$", "$z_0$"), **kwargs)


def ws1_cylinders_figure(L: float, targets: dict, cases=None):
    """The workspaces ``WS_1(alpha)`` as cylinders about ``z_0``, with the targets (Fig. E5.1).

    ``cases`` is a sequence of ``(alpha, colour, legend label)`` (default: 0,
    -pi/4, pi/3), each drawn as the cylinder of radius ``L |cos alpha|``;
    ``targets`` maps ``"r_d1"`` ... ``"r_d4"`` to ``(p_x, p_y, p_z, alpha)``,
    each drawn with its footprint on ``z_0 = 0``. Returns the axes.
    """
    from ..models.rppr_robot import ws1_radius

    if cases is None:
        cases = ((0.0, "tab:red", r"$\alpha = 0$: $R = L$ (boundary of $WS_2$)"),
                 (-np.pi / 4, "tab:blue", r"$\alpha = -\pi/4$: $R = L/\sqrt{2}$"),
                 (np.pi / 3, "tab:green", r"$\alpha = \pi/3$: $R = L/2$"))
    ax = make_3d_axes(limits=((-3, 3), (-3, 3), (0, 5)), figsize=(5.5, 4.6), elev=24, azim=-60,
                      labels=("$x_0$", "$y_0$", "$z_0$"))
    t = np.linspace(0, 2 * np.pi, 60)
    z = np.array([0.0, 5.0])
    for a_ws, color, label in cases:
        R_ws = ws1_radius(a_ws, L)
        X, Z = np.meshgrid(R_ws * np.cos(t), z)
        Y, _ = np.meshgrid(R_ws * np.sin(t), z)
        ax.plot_surface(X, Y, Z, color=color, alpha=0.07, linewidth=0)
        ax.plot(R_ws * np.cos(t), R_ws * np.sin(t), 0 * t, color=color, lw=1.2, label=label)
    ax.plot([0, 0], [0, 0], [0, 5], "k-", lw=1)
    for name, target in targets.items():
        marker, p = _MARKERS.get(name, "o"), target[:3]
        ax.scatter(*p, marker=marker, s=40, color="k", depthshade=False)
        # down to its footprint on z0 = 0
        ax.plot([p[0], p[0]], [p[1], p[1]], [0, p[2]], "k:", lw=0.8)
        ax.scatter(p[0], p[1], 0, marker=marker, s=14, color="0.4", depthshade=False)
        ax.text(p[0] + 0.15, p[1] + 0.15, p[2] + 0.2, _target_tex(name), fontsize=10)
    ax.legend(loc="upper left", fontsize=9, frameon=False)
    return ax


def inverse_classes_figure(alphas, radii, targets: dict, offsets: dict):
    """The classes of the RPPR inverse problem in the plane ``(alpha, rho)``, with the targets (Fig. E5.2).

    ``radii`` is ``L |cos alpha|`` on ``alphas``: above it two solutions,
    below none, on it one; ``rho = 0`` at ``alpha = +-pi/2`` leaves ``q_1``
    free. ``targets`` maps names to ``(p_x, p_y, p_z, alpha)``; ``offsets``
    maps each name to ``(panel, (dx, dy))``, its label's offset in points on
    the main panel (``"main"``) or on the inset that zooms on ``alpha = 0``,
    ``rho = L`` (``"zoom"``). Returns the figure.
    """
    rho = {name: np.hypot(*target[:2]) for name, target in targets.items()}
    fig, ax = plt.subplots(figsize=(6.4, 4))
    zoom = ax.inset_axes([0.68, 0.4, 0.29, 0.36])  # r_d3, r_d4 at alpha = 0
    for axis in (ax, zoom):
        axis.fill_between(alphas, radii, 4.4, color="tab:green", alpha=0.15, label="regular: two solutions")
        axis.fill_between(alphas, 0, radii, color="tab:gray", alpha=0.25, label="no solution")
        axis.plot(alphas, radii, "tab:orange", lw=2, label=r"$\rho = L|\cos\alpha|$: $q_3 = 0$, one solution")
        for name in targets:                       # hollow, except the X
            marker = _MARKERS.get(name, "o")
            axis.plot(targets[name][3], rho[name], marker, color="k", ms=7, mew=1.5,
                      mfc="k" if marker == "X" else "white", zorder=4)
    ax.plot([-np.pi / 2, np.pi / 2], [0, 0], "o", color="tab:purple", mfc="none", mew=2, ms=13,
            label=r"$q_1$ free ($\rho = 0$, $\alpha = \pm\pi/2$)")
    for name, (panel, offset) in offsets.items():
        axis = {"main": ax, "zoom": zoom}[panel]
        axis.annotate(_target_tex(name), (targets[name][3], rho[name]), xytext=offset, textcoords="offset points")
    zoom.set(xlim=(-0.3, 0.3), ylim=(1.33, 1.57))
    zoom.tick_params(labelsize=8.5)
    ax.indicate_inset_zoom(zoom, edgecolor="0.3")
    ax.set(xlabel=r"$\alpha$ [rad]", ylabel=r"$\rho = \sqrt{p_x^2 + p_y^2}$ [m]",
           xlim=(-np.pi, np.pi), ylim=(-0.15, 4.4))
    ax.set_xticks(np.pi * np.array([-1, -0.5, 0, 0.5, 1]), [r"$-\pi$", r"$-\pi/2$", "0", r"$\pi/2$", r"$\pi$"])
    ax.legend(loc="upper center", fontsize=8.5, ncol=2, frameon=False)
    fig.tight_layout()
    return fig


def rppr_path_animation(chain, path, phases, targets: dict, alt: str, interval: int = 160):
    """The RPPR robot along ``path``, a faint second pose beside it, the targets marked.

    ``path`` is a sequence of ``(q, q_other)``: the configuration drawn and
    the faint one (``None``: drawn at ``q``); ``phases[k]`` names the phase
    of frame ``k``, captioned with ``q_3 = det J``. ``targets`` maps names to
    positions (their first three entries are drawn). Every text 11 pt (12 px
    at the 80 dpi of the frames). Returns the
    :class:`~robotics1.plotting.animation.EmbeddedAnimation`.
    """
    if len(phases) != len(path):
        raise ValueError(f"Expected one phase per frame ({len(path)}), got {len(phases)}.")
    fs = 11                                       # 12 px at dpi 80
    fig = plt.figure(figsize=(5, 4), dpi=80)
    fig.subplots_adjust(left=0, right=1, bottom=0.02, top=0.98)
    ax = _rppr_axes(fig.add_subplot(projection="3d"), ((-1, 3), (-1, 3), (0, 5.5)), ticks=False, azim=-60)
    ax.set(xticks=range(-1, 4), yticks=range(-1, 4), zticks=range(6))  # 1 m grid
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.label.set_size(fs)
    for name, target in targets.items():
        p = np.asarray(target[:3], dtype=float)
        ax.scatter(*p, color="k", marker=_MARKERS.get(name, "o"), s=20, depthshade=False)
        ax.text(*(p + 0.2), _target_tex(name), fontsize=fs)
    q0 = path[0][0]
    ghost = RobotArtist3D(ax, chain, q0, frames=False, link_color="0.75", joint_color="0.85")
    robot = RobotArtist3D(ax, chain, q0, frames=False)
    label = fig.text(0.02, 0.97, "", fontsize=fs, va="top")  # in the frame

    def frame(k):
        qk, q_other = path[k]
        robot.set_data(qk)
        ghost.set_data(q_other if q_other is not None else qk)
        label.set_text(f"{phases[k]}\n$q_3 = \\det J = {qk[2]:+.3f}$ m")
        return []

    anim = FuncAnimation(fig, frame, frames=len(path), interval=interval, blit=False)
    return to_html(anim, alt=alt)


def plot_rppr_case(ax, target, L: float, title: str | None = None):
    """The RPPR robot at every inverse kinematics solution of ``target``, on the 3D axes ``ax``.

    Draws the cylinder of ``WS_1(alpha)`` (orange: two circles and eight
    generators), the target with its footprint, and the robot at each
    solution (the first on top, the others faded; for ``q_1`` free, at four
    values of ``q_1``). The title is ``title``, or the case's kind. Returns
    the :class:`~robotics1.models.rppr_robot.RPPRInverse` of the target.
    """
    from ..models import rppr_robot as rppr

    res = rppr.inverse_kinematics(target, L)
    chain_L = rppr.dh_chain(L)
    R_ws = rppr.ws1_radius(target[3], L)
    t = np.linspace(0, 2 * np.pi, 48)
    for zc in (0.0, 5.5):
        ax.plot(R_ws * np.cos(t), R_ws * np.sin(t), zc + 0 * t, color="tab:orange", lw=1)
    # generators of the cylinder
    for a_gen in np.linspace(0, 2 * np.pi, 8, endpoint=False):
        ax.plot([R_ws * np.cos(a_gen)] * 2, [R_ws * np.sin(a_gen)] * 2, [0, 5.5], color="tab:orange", lw=0.4)
    ax.scatter(*target[:3], color="k", s=25, depthshade=False)
    # down to its footprint
    ax.plot([target[0]] * 2, [target[1]] * 2, [0, target[2]], "k:", lw=0.8)
    ax.scatter(target[0], target[1], 0, color="0.4", s=10, depthshade=False)
    if res.kind == "singular-infinite":
        qs = [res.family(a) for a in (0, np.pi / 2, np.pi, 3 * np.pi / 2)]
    else:
        qs = [np.array(x) for x in res.solutions]
    # the first solution drawn last, on top
    for k, qk in reversed(list(enumerate(qs))):
        faded = dict(link_color="0.65", joint_color="0.8") if k else {}
        RobotArtist3D(ax, chain_L, qk, frames=False, **faded)
    ax.set_title(title or res.kind, fontsize=11)
    return res
