r"""The chapters' explorers: a figure drawn once and the callback that redraws it in place.

Each function returns ``(show, live)``: ``show`` is the callback that
``ipywidgets.interact`` calls with the controls of the exercise's
specification (:meth:`robotics1.exam.spec.Exercise.widgets`), and ``live`` the
:class:`~robotics1.plotting.live.LiveFigure` whose ``widget`` the cell shows.
A change redraws only what it moves; ``show`` prints the results the static
page's live widget shows too.

Examples
--------
>>> show, live = cylinder_explorer()
>>> show(0.5, 0.1, 0.0, 0.0, 0.0)          # not rolled: the rest pose, centre (h/2, 0, r)
[[  0.0000   0.0000   1.0000   0.2500]
 [  1.0000   0.0000   0.0000   0.0000]
 [  0.0000   1.0000   0.0000   0.1000]
 [  0.0000   0.0000   0.0000   1.0000]]
"""

from __future__ import annotations

import numpy as np

from ..models import ppr_robot
from ..models.rolling_cylinder import cylinder_pose
from ..printing import print_matrix
from ..rotations import euler_from_rotation, rotation_from_euler
from .chapters import GREY, plot_rppr_case
from .frames import CylinderArtist, FrameArtist, make_3d_axes, plot_frame, plot_ground
from .live import Layer, LiveFigure
from .robots import RobotArtist2D, plot_boundary

__all__ = ["rotation_explorer", "cylinder_explorer", "ppr_explorer", "rppr_explorer"]


def rotation_explorer():
    """Exercise 1: the rotation of any Euler/RPY sequence and its classified inverse.

    ``show(convention, a1, a2, a3)`` (``convention = (sequence, axes)``) moves RF_b and
    prints R, the inverse's description and, when singular, two members of the family."""
    live = LiveFigure(figsize=(4, 3.4))
    ax = make_3d_axes(live.fig.add_subplot(projection="3d"), limits=1.15)
    plot_frame(np.eye(3), ax=ax, label="w", colors=GREY, linewidth=1.0)
    body = FrameArtist(ax, label="b", linewidth=2.5)

    def show(convention, a1, a2, a3):
        seq, axes = convention
        R = rotation_from_euler(seq, (a1, a2, a3), axes=axes)
        inverse = euler_from_rotation(R, seq, axes=axes)
        print_matrix(R)
        print(inverse.describe())
        if inverse.kind == "singular":
            members = [tuple(round(v, 4) for v in inverse.family(t)) for t in (0.0, 1.0)]
            print("family, first angle t = 0 and t = 1:", members)
        body.set_data(R)
        live.redraw()

    return show, live


def cylinder_explorer():
    """Exercise 2: the rolling cylinder's final pose.

    ``show(h, r, d, vartheta, varphi)`` moves the cylinder and RF_c (a new radius or height
    replaces the cylinder alone) and prints the pose."""
    live = LiveFigure(figsize=(5, 4))
    ax = make_3d_axes(live.fig.add_subplot(projection="3d"), limits=[(-3.5, 3.5), (-3.5, 3.5), (0.0, 1.0)])
    plot_ground(ax)
    plot_frame(np.eye(4), ax=ax, length=0.5, label="w")
    body, drawn = Layer(ax), {}

    def show(h, r, d, vartheta, varphi):
        T = cylinder_pose(h, r, d, vartheta, varphi)
        if drawn.get("size") != (r, h):
            body.remove()
            with body:
                drawn["cylinder"] = CylinderArtist(ax, r, h)
                drawn["frame"] = FrameArtist(ax, length=max(0.3, 1.5 * r), label="c")
            drawn["size"] = (r, h)
        drawn["cylinder"].set_data(T)
        drawn["frame"].set_data(T)
        live.redraw()
        print_matrix(T)

    return show, live


def ppr_explorer(q3_range):
    """Exercise 3: the PPR robot in its primary workspace, for the range ``q3_range`` of q3 [rad].

    ``show(q1_, q2_, q3_deg, q1_min, q1_max, q2_min, q2_max, L_)`` moves the robot; the
    workspace is computed and drawn again only when its limits or L change (limits closer
    than 2L: the package's refusal is shown as the title)."""
    q3_range = tuple(float(v) for v in q3_range)
    live = LiveFigure(figsize=(6, 4.6))
    ax = live.fig.add_subplot()
    view = dict(xlim=(-0.5, 4), ylim=(-0.5, 3.5))
    ax.set(xlabel="$x_w$", ylabel="$y_w$", **view)
    workspace, drawn = Layer(ax), {}

    def show(q1_, q2_, q3_deg, q1_min, q1_max, q2_min, q2_max, L_):
        limits = (q1_min, q1_max, q2_min, q2_max, L_)
        if drawn.get("limits") != limits:
            workspace.remove()
            ax.set_title("")
            with workspace:
                try:
                    W = ppr_robot.workspace(L_, (q1_min, q1_max), (q2_min, q2_max), q3_range)
                    plot_boundary(W, ax=ax, color="gold")
                except ValueError as err:  # limits too close: q_iM - q_im > 2L
                    ax.set_title(str(err)[:70], fontsize=8)
            drawn["limits"] = limits
        q = (q1_, q2_, np.radians(q3_deg))
        if drawn.get("L") != L_:
            for artist in drawn["robot"].artists if "robot" in drawn else []:
                artist.remove()
            drawn["robot"] = RobotArtist2D(ax, ppr_robot.dh_chain(L_), q, frames=["0", "1", "2", "3"], world=True,
                                           gripper=(0.12, 0.09), joint_size=0.08, frame_length=0.25)
            drawn["L"] = L_
        drawn["robot"].set_data(q)
        ax.set(**view)
        live.redraw()

    return show, live


def rppr_explorer():
    """Exercise 5: the RPPR robot at every solution of its inverse kinematics.

    ``show(p_x, p_y, p_z, alpha_d, L_len)`` replaces what
    :func:`~robotics1.plotting.chapters.plot_rppr_case` drew (the number of solutions
    varies: for q1 free, four values of q1) and prints the classified result."""
    live = LiveFigure(figsize=(5, 4))
    ax = make_3d_axes(ax=live.fig.add_subplot(projection="3d"), limits=((-3, 3), (-3, 3), (0, 5.5)),
                      labels=("$x_0$", "$y_0$", "$z_0$"), azim=-60)
    case = Layer(ax)

    def show(p_x, p_y, p_z, alpha_d, L_len):
        case.remove()
        with case:
            res = plot_rppr_case(ax, (p_x, p_y, p_z, alpha_d), L_len)
        live.redraw()
        print(res)

    return show, live
