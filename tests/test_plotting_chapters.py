"""Tests of robotics1.plotting.chapters: each chapter figure and animation, drawn from small data.

What each function is asked to show is checked on its artists (titles,
captions, panels, the last frame equal to the last pose), and a mismatch
between data and captions is refused naming the argument.
"""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from robotics1.exam import exam_values
from robotics1.models import ppr_robot, rppr_robot as rppr  # noqa: E402
from robotics1.models.rolling_cylinder import cylinder_pose  # noqa: E402
from robotics1.plotting.chapters import (  # noqa: E402
    GREY, cylinder_sweeps_figure, inverse_classes_figure, inverse_sweep_figure, link_acceleration_figure,
    moving_frame_animation, orientations_figure, plot_rppr_case, ppr_robot_figure, rolling_animation,
    rppr_path_animation, workspace_trace_animation, ws1_cylinders_figure)
from robotics1.plotting.animation import EmbeddedAnimation  # noqa: E402
from robotics1.rotations import rot_x, rot_z  # noqa: E402

TARGETS = {"r_d1": (2.0, 2.0, 4.0, -np.pi / 4), "r_d2": (0.0, 0.0, 3.0, np.pi / 2),
           "r_d3": (1.0, 1.0, 2.0, 0.0), "r_d4": (0.0, 1.5, 4.0, 0.0)}


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def _texts(fig):
    return [t.get_text() for t in fig.texts]


def test_orientations_figure_one_panel_per_frame_with_the_axis_in_the_last():
    fig = orientations_figure([(np.eye(3), "i", "a"), (rot_z(0.3), "f", "b")], axis=(0, 0, 1))
    assert [ax.get_title() for ax in fig.axes] == ["$RF_i$: a", "$RF_f$: b"]
    last = fig.axes[-1]
    assert any(t.get_text() == r"$\boldsymbol{r}$" for t in last.texts)
    assert not any(t.get_text() == r"$\boldsymbol{r}$" for t in fig.axes[0].texts)
    assert GREY == ("0.55", "0.55", "0.55")


def test_moving_frame_animation_ends_on_the_last_rotation_with_each_caption():
    path = [rot_z(0.1 * k) for k in range(4)]
    anim, moving = moving_frame_animation(path, (np.eye(3), "i"), [f"k = {k}" for k in range(4)],
                                          axes=(0, 0, 1), alt="a frame turns")
    assert isinstance(anim, EmbeddedAnimation) and anim.n_frames == 4
    assert np.allclose(moving.T[:3, :3], path[-1])
    assert anim.captions == ("k = 0", "k = 1", "k = 2", "k = 3")
    per_frame = [np.eye(3)[k % 3] for k in range(4)]        # one axis per frame
    anim, _ = moving_frame_animation(path, (rot_x(1.0), "i"), list("abcd"), axes=per_frame, alt="x")
    assert anim.n_frames == 4
    with pytest.raises(ValueError, match="caption"):
        moving_frame_animation(path, (np.eye(3), "i"), ["only one"], axes=(0, 0, 1), alt="x")


def test_inverse_sweep_figure_breaks_wrapping_lines():
    middle = np.linspace(-np.pi, np.pi, 9)
    branches = np.zeros((2, 9, 3))
    branches[0, :, 0] = [3.0, 3.1, -3.1, -3.0, np.nan, 0, 0, 0, 0]   # wraps between 3.1 and -3.1
    fig = inverse_sweep_figure(middle, branches, mark=0.5)
    top, bottom = fig.axes
    assert top.get_ylabel() == r"$\sigma$"
    phi_plus = bottom.get_lines()[0].get_ydata()
    assert np.isnan(phi_plus[2]) and phi_plus[1] == 3.1       # broken where it wraps
    assert len(bottom.get_legend().get_texts()) == 6


def test_rolling_animation_carries_the_cylinder_to_the_last_pose():
    poses = [cylinder_pose(0.5, 0.1, d, 0.0, 0.0) for d in (0.0, 0.2, 0.4)]
    anim, cylinder, frame = rolling_animation(poses, ["a", "b", "c"], 0.1, 0.5, alt="rolls")
    assert anim.n_frames == 3 and anim.captions[-1] == "c"
    assert np.allclose(cylinder.T, poses[-1]) and np.allclose(frame.T, poses[-1])
    with pytest.raises(ValueError, match="caption"):
        rolling_animation(poses, ["a"], 0.1, 0.5, alt="x")


def test_cylinder_sweeps_figure_has_three_panels():
    exam = {k: float(v) for k, v in exam_values("ex2").items()}   # the exam's data (the data file)
    fig = cylinder_sweeps_figure(lambda name, value: cylinder_pose(**{**exam, name: value}),
                                 0.1, 0.5, 1.5, cylinder_pose(**exam))
    titles = [ax.get_title() for ax in fig.axes]
    assert len(titles) == 3 and titles[0].startswith("$d$") and "varphi" in titles[2]
    assert fig.get_size_inches().tolist() == [6.2, 11.0]


#: the book's numeric example of Exercise 3 (the data file), as floats
PPR = {k: float(v) for k, v in exam_values("ex3").items()}


def test_ppr_robot_figure_marks_the_joint_variables():
    L = PPR["L"]
    ax = ppr_robot_figure(ppr_robot.dh_chain(L), (1.0, 1.2, -np.pi / 6))
    texts = {t.get_text() for t in ax.texts}
    assert {"$q_1$", "$q_2$", "$q_3$", "$L$", "$P$"} <= texts
    assert ax.get_xlim() == (-0.4, 2.0)


def test_workspace_trace_animation_one_frame_per_point():
    L = PPR["L"]
    W = ppr_robot.workspace(L, (PPR["q1_min"], PPR["q1_max"]), (PPR["q2_min"], PPR["q2_max"]),
                            (PPR["q3_min"], PPR["q3_max"]))
    path = W.resample(5)
    q_path = ppr_robot.from_workspace(W.preimage(path))
    anim = workspace_trace_animation(W, ppr_robot.dh_chain(L), q_path, path, alt="traces")
    assert anim.n_frames == 5
    with pytest.raises(ValueError, match="configuration"):
        workspace_trace_animation(W, ppr_robot.dh_chain(L), q_path[:2], path, alt="x")


def test_link_acceleration_figure_marks_the_exams_point():
    acc = lambda J, n: 10 / (7.1e-4 * n + np.asarray(J) / n)   # noqa: E731
    grid = np.linspace(0.02, 1.2, 20)
    fig = link_acceleration_figure(acc, acc(grid, 20), grid, np.linspace(2, 60, 20), 0.284, 20.0, 20.0)
    left, right = fig.axes
    assert left.texts[0].get_text() == "$J_l = J_m n^2 = 0.284$"
    assert right.texts[0].get_text() == r"$n^\star = 20$"


def test_ws1_cylinders_figure_draws_every_target():
    ax = ws1_cylinders_figure(1.5, TARGETS)
    assert {t.get_text() for t in ax.texts} == {"$r_{d1}$", "$r_{d2}$", "$r_{d3}$", "$r_{d4}$"}
    assert len(ax.get_legend().get_texts()) == 3


def test_inverse_classes_figure_labels_on_their_panels():
    alphas = np.linspace(-np.pi, np.pi, 73)
    radii = 1.5 * np.abs(np.cos(alphas))
    fig = inverse_classes_figure(alphas, radii, TARGETS, {"r_d1": ("main", (7, 4)), "r_d3": ("zoom", (8, -4))})
    main, = fig.axes
    zoom, = main.child_axes                                  # the inset
    assert [t.get_text() for t in main.texts] == ["$r_{d1}$"]
    assert [t.get_text() for t in zoom.texts] == ["$r_{d3}$"]


def test_rppr_path_animation_captions_each_phase_with_q3():
    chain = rppr.dh_chain(1.5)
    q = np.array([0.0, 1.0, 0.5, 0.0])
    path = [(q, None), (q + [0, 0, 0.5, 0], q)]
    anim = rppr_path_animation(chain, path, ["one", "two"], {"r_d1": TARGETS["r_d1"]}, alt="moves")
    assert anim.n_frames == 2
    assert anim.captions == ("one\n$q_3 = \\det J = +0.500$ m", "two\n$q_3 = \\det J = +1.000$ m")
    with pytest.raises(ValueError, match="phase"):
        rppr_path_animation(chain, path, ["one"], {}, alt="x")


@pytest.mark.parametrize("name, kind, robots", [("r_d1", "regular", 2), ("r_d2", "singular-infinite", 4),
                                                ("r_d3", "none", 0), ("r_d4", "singular-single", 1)])
def test_plot_rppr_case_draws_the_robot_at_every_solution(name, kind, robots):
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    before = len(ax.collections)
    res = plot_rppr_case(ax, TARGETS[name], 1.5)
    assert res.kind == kind and ax.get_title() == kind
    assert res.kind == rppr.inverse_kinematics(TARGETS[name], 1.5).kind
    drawn = len(ax.collections) - before - 2                  # minus the target and its footprint
    assert (drawn > 0) == (robots > 0)
    plot_rppr_case(ax, TARGETS[name], 1.5, title="given")
    assert ax.get_title() == "given"
