"""Tests of robotics1.plotting: the drawn geometry equals the pose (frames and
bodies), and labels sit where the options put them (robots, workspaces)."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import sympy as sp  # noqa: E402

from robotics1.plotting.frames import (  # noqa: E402
    CylinderArtist, FrameArtist, GroundArtist, make_3d_axes, plot_cylinder, plot_frame, plot_ground, pose_array)
from robotics1.plotting.robots import FrameArtist2D, RobotArtist2D, plot_boundary  # noqa: E402
from robotics1.rotations import rot_x, rot_z  # noqa: E402
from workspace_shapes import polygon  # noqa: E402
from robotics1.transforms import rotation_transform, transform_from, translation  # noqa: E402


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def _pose(seed):
    rng = np.random.default_rng(seed)
    return transform_from(rot_z(rng.uniform(-3, 3)) @ rot_x(rng.uniform(-3, 3)), rng.uniform(-1, 1, 3))


def _line_xyz(line):
    return np.array(line.get_data_3d(), dtype=float)  # shape (3, n)


def test_make_3d_axes_limits_and_equal_aspect():
    ax = make_3d_axes(limits=[(0, 2), (-1, 1), (0, 0.5)])
    assert ax.name == "3d"
    assert ax.get_xlim() == (0, 2) and ax.get_zlim() == (0, 0.5)
    aspect = np.asarray(ax.get_box_aspect())
    np.testing.assert_allclose(aspect / aspect[0], [1, 1, 0.25])
    ax2 = make_3d_axes(limits=0.5)
    assert ax2.get_ylim() == (-0.5, 0.5)
    assert make_3d_axes(ax=ax) is ax


@pytest.mark.parametrize("bad", [0, -1.0, [(0, 1), (0, 1)], [(1, 0), (0, 1), (0, 1)], "big"])
def test_make_3d_axes_bad_limits(bad):
    with pytest.raises(ValueError, match="Expected limits"):
        make_3d_axes(limits=bad)


def test_make_3d_axes_rejects_2d_axes():
    _, ax = plt.subplots()
    with pytest.raises(ValueError, match="Expected a 3D axes"):
        make_3d_axes(ax=ax)


@pytest.mark.parametrize("seed", range(5))
def test_frame_artist_draws_the_columns_of_R_from_the_origin(seed):
    T = _pose(seed)
    ax = make_3d_axes()
    fa = FrameArtist(ax, T, length=0.7, label="c")
    for k, line in enumerate(fa.lines):
        xyz = _line_xyz(line)
        np.testing.assert_allclose(xyz[:, 0], T[:3, 3], atol=1e-12)
        np.testing.assert_allclose(xyz[:, 1], T[:3, 3] + 0.7 * T[:3, k], atol=1e-12)
    assert [t.get_text() for t in fa.texts] == ["$x_{c}$", "$y_{c}$", "$z_{c}$"]
    # x red, y green, z blue
    assert [matplotlib.colors.to_hex(ln.get_color()) for ln in fa.lines] == [
        matplotlib.colors.to_hex(c) for c in ("tab:red", "tab:green", "tab:blue")]


def test_frame_artist_set_data_moves_it_and_returns_artists():
    ax = make_3d_axes()
    fa = FrameArtist(ax, length=1.0, label="w")
    np.testing.assert_allclose(_line_xyz(fa.lines[2])[:, 1], [0, 0, 1])
    T = translation(0.5, 0.0, 0.0) @ rotation_transform("x", np.pi / 2)
    artists = fa.set_data(T)
    assert artists == fa.artists and len(artists) == 7
    np.testing.assert_allclose(_line_xyz(fa.lines[2])[:, 1], [0.5, -1, 0], atol=1e-12)
    np.testing.assert_allclose(fa.T, T)


def test_plot_frame_accepts_rotation_and_sympy_and_returns_ax():
    ax = plot_frame(rot_z(sp.pi / 2), length=1.0)
    assert ax.name == "3d"
    xyz = _line_xyz(ax.lines[0])
    np.testing.assert_allclose(xyz[:, 1], [0, 1, 0], atol=1e-12)
    ax2 = plot_frame(np.eye(4), ax=ax, label="0")
    assert ax2 is ax


@pytest.mark.parametrize("bad, match", [
    (np.ones((2, 2)), "Expected a pose"),
    (np.diag([1.0, 1.0, 2.0, 1.0]), "orthonormal"),
    (rot_z(sp.Symbol("q")), "numeric pose"),
])
def test_bad_poses(bad, match):
    with pytest.raises(ValueError, match=match):
        pose_array(bad)


def test_bad_length():
    with pytest.raises(ValueError, match="Expected length to be positive"):
        FrameArtist(make_3d_axes(), length=0)


def test_frame_artist_lengths_label_distances_and_origin_label_per_axis():
    # a world frame drawn as in Exercise 2: each axis its own length, the
    # labels at chosen distances, the origin named off the point
    T = transform_from(rot_z(np.pi / 2), [1.0, 2.0, 0.5])  # x -> y_w, y -> -x_w
    ax = make_3d_axes(limits=3.0)
    frame = FrameArtist(ax, T, length=(0.7, 0.3, 0.4), label="w", label_at=(0.8, 0.5, 0.45),
                        origin_label=True, origin_offset=(0.1, 0.0, -0.2))
    o = np.array([1.0, 2.0, 0.5])
    tips = {"x": o + [0, 0.7, 0], "y": o + [-0.3, 0, 0], "z": o + [0, 0, 0.4]}
    at = {"x": o + [0, 0.8, 0], "y": o + [-0.5, 0, 0], "z": o + [0, 0, 0.45]}
    for n in "xyz":
        np.testing.assert_allclose(_line_xyz(frame.axis_line(n))[:, 1], tips[n], atol=1e-12)
        np.testing.assert_allclose(frame.axis_label(n).get_position_3d(), at[n], atol=1e-12)
    # the offset is along the frame's own axes: x_w of the frame is y of the world
    np.testing.assert_allclose(frame.origin_text.get_position_3d(), o + [0, 0.1, -0.2], atol=1e-12)
    assert frame.origin_text.get_text() == "  $O_{w}$"
    assert frame.origin_text in frame.artists and len(frame.artists) == 8
    assert frame.length == 0.7 and list(frame.lengths) == [0.7, 0.3, 0.4]
    # the default label distance is 1.15 times each axis's own length
    default = FrameArtist(ax, length=(1.0, 2.0, 0.5), label="c")
    np.testing.assert_allclose(default.axis_label("y").get_position_3d(), [0, 2.3, 0], atol=1e-12)
    assert default.origin_text is None


def test_frame_artist_unnamed_axes_and_clipping():
    ax = make_3d_axes(limits=1.0)
    frame = FrameArtist(ax, length=0.3, label="w", names=False, origin_label=True)
    assert frame.texts == [] and frame.origin_text is not None
    with pytest.raises(ValueError, match="Expected a frame drawn with its axes named"):
        frame.axis_label("x")
    # x axes reaching out of the box: a clipped frame's tip is not drawn (the
    # projected point is NaN after a draw), an unclipped one's is
    clipped = FrameArtist(ax, length=(3.0, 0.3, 0.3), clip=True)
    whole = FrameArtist(ax, length=(3.0, 0.3, 0.3))
    ax.figure.canvas.draw()
    assert np.isnan(clipped.axis_line("x").get_xydata()[1]).all()
    assert np.isfinite(clipped.axis_line("y").get_xydata()).all()
    assert np.isfinite(whole.axis_line("x").get_xydata()).all()


@pytest.mark.parametrize("kwargs, match", [
    pytest.param(dict(length=(1.0, 2.0)), r"Expected length to hold 3 real numbers", id="two-lengths"),
    pytest.param(dict(length=(1.0, -2.0, 1.0)), r"Expected length\[1\] to be positive", id="negative-length"),
    pytest.param(dict(label_at=(1.0, 0.0, 1.0), label="c"), r"Expected label_at\[1\] to be positive",
                 id="zero-label-at"),
    pytest.param(dict(origin_label=True), r"Expected a label to name the origin with", id="origin-without-label"),
    pytest.param(dict(label="w", origin_label=True, origin_offset=(0, 1)),
                 r"Expected origin_offset to hold 3 real numbers", id="two-offsets"),
])
def test_frame_artist_bad_options(kwargs, match):
    with pytest.raises(ValueError, match=match):
        FrameArtist(make_3d_axes(), **kwargs)


@pytest.mark.parametrize("seed", range(4))
def test_cylinder_vertices_lie_on_the_surface_at_the_pose(seed):
    T = _pose(seed)
    r, h = 0.3, 1.2
    ax = make_3d_axes()
    cyl = CylinderArtist(ax, r, h, T=T, n_sides=12)
    R, o = T[:3, :3], T[:3, 3]
    for face in cyl._faces:
        world = face @ R.T + o
        local = (world - o) @ R  # back to the cylinder frame
        np.testing.assert_allclose(np.hypot(local[:, 0], local[:, 1]), r, atol=1e-12)
        assert np.all(np.abs(np.abs(local[:, 2]) - h / 2) < 1e-12)
    mark = _line_xyz(cyl.mark).T
    np.testing.assert_allclose(mark[0], o - h / 2 * R[:, 2], atol=1e-12)   # centre of the bottom face
    np.testing.assert_allclose(mark[1], o - h / 2 * R[:, 2] + r * R[:, 0], atol=1e-12)  # along x
    np.testing.assert_allclose(mark[3], o + h / 2 * R[:, 2], atol=1e-12)


def test_cylinder_set_data_turns_the_mark():
    ax = make_3d_axes()
    cyl = CylinderArtist(ax, 0.1, 0.5)
    before = _line_xyz(cyl.mark)[:, 1]
    np.testing.assert_allclose(before, [0.1, 0, -0.25], atol=1e-12)
    cyl.set_data(rotation_transform("z", np.pi / 2))
    np.testing.assert_allclose(_line_xyz(cyl.mark)[:, 1], [0, 0.1, -0.25], atol=1e-12)
    assert len(cyl.set_data(np.eye(4))) == 2


def test_ground_artist_spans_the_limits_it_is_given_and_follows_them():
    from mpl_toolkits.mplot3d import proj3d
    ax = make_3d_axes(limits=[(0, 2), (-1, 3), (0, 1)])
    ground = GroundArtist(ax, z=0.25)

    def drawn_matches(corners):
        # what the axes draws: the corners projected with the axes' own projection
        ax.figure.canvas.draw()
        x, y, _ = proj3d.proj_transform(*np.array(corners, dtype=float).T, ax.get_proj())
        np.testing.assert_allclose(ground.patch.get_paths()[0].vertices[:4], np.column_stack([x, y]),
                                   atol=1e-12)

    np.testing.assert_allclose(ground.corners, [[0, -1, 0.25], [2, -1, 0.25], [2, 3, 0.25], [0, 3, 0.25]])
    drawn_matches(ground.corners)
    assert ground.set_limits((0.5, 1), (0, 2)) == [ground.patch]
    np.testing.assert_allclose(ground.corners, [[0.5, 0, 0.25], [1, 0, 0.25], [1, 2, 0.25], [0.5, 2, 0.25]])
    drawn_matches(ground.corners)
    assert ax.get_xlim() == (0, 2)  # moving the ground does not rescale the axes


def test_cylinder_bad_input_and_plot_helpers():
    ax = make_3d_axes()
    with pytest.raises(ValueError, match="Expected radius to be positive"):
        CylinderArtist(ax, -1, 1)
    with pytest.raises(ValueError, match="n_sides"):
        CylinderArtist(ax, 1, 1, n_sides=2)
    assert plot_cylinder(np.eye(4), 0.1, 0.5, ax=ax, mark_color=None) is ax
    assert plot_ground(ax) is ax
    assert ax.get_xlim() == (-1, 1)  # drawing does not rescale the axes


def test_animation_of_frame_and_cylinder_renders():
    from matplotlib.animation import FuncAnimation

    from robotics1.plotting.animation import to_html

    ax = make_3d_axes(figsize=(2, 2))
    cyl = CylinderArtist(ax, 0.2, 0.5)
    fa = FrameArtist(ax, length=0.3, label="c")

    def update(i):
        T = rotation_transform("z", -i / 2)
        return [*cyl.set_data(T), *fa.set_data(T)]

    anim = FuncAnimation(ax.figure, update, frames=3)
    html = to_html(anim)
    assert "_anim_img" in html.data


def _unit_square():
    return polygon((0, 0), (1, 0), (1, 1), (0, 1))


def _corner_labels(ax):
    return {t.get_text(): np.array(t.get_position()) for t in ax.texts}


def test_plot_boundary_puts_each_corner_label_outward_at_its_distance():
    # the unit square: the middle is (1/2, 1/2), the size 1, so P_k's label
    # lies d / sqrt(2) out along both axes from its corner
    _, ax = plt.subplots()
    plot_boundary(_unit_square(), ax=ax, label_distance={1: 0.2, 3: 0.1})
    u = 1 / np.sqrt(2)
    expected = {"$P_{1}$": [-0.2 * u, -0.2 * u], "$P_{2}$": [1 + 0.05 * u, -0.05 * u],
                "$P_{3}$": [1 + 0.1 * u, 1 + 0.1 * u], "$P_{4}$": [-0.05 * u, 1 + 0.05 * u]}
    labels = _corner_labels(ax)
    assert labels.keys() == expected.keys()
    for name, xy in expected.items():
        np.testing.assert_allclose(labels[name], xy, atol=1e-12, err_msg=name)
    _, ax = plt.subplots()
    plot_boundary(_unit_square(), ax=ax, label_distance=0.3, prefix="Q")
    np.testing.assert_allclose(_corner_labels(ax)["$Q_{2}$"], [1 + 0.3 * u, -0.3 * u], atol=1e-12)


@pytest.mark.parametrize("distance, match", [
    pytest.param({5: 0.1}, r"Expected label_distance to name corners among 1..4, got \[5\]", id="no-corner-5"),
    pytest.param({1: -0.1}, r"Expected label_distance\[1\] to be positive", id="negative-for-one"),
    pytest.param(0, r"Expected label_distance to be positive", id="zero"),
])
def test_plot_boundary_bad_label_distance(distance, match):
    with pytest.raises(ValueError, match=match):
        plot_boundary(_unit_square(), label_distance=distance)


def test_frame_labels_beside_their_axes():
    # a frame turned 30 degrees in the sheet: each in-plane label 1.3 lengths
    # out along its axis, then label_side to the axis's left (+90 degrees)
    _, ax = plt.subplots()
    c, s = np.cos(np.pi / 6), np.sin(np.pi / 6)
    T = np.array([[c, -s, 0, 1.0], [s, c, 0, 2.0], [0, 0, 1, 0], [0, 0, 0, 1]])
    frame = FrameArtist2D(ax, "1", [1, 0, 0], [0, 1, 0], length=0.5, label_side=0.2)
    frame.set_data(T)
    o = np.array([1.0, 2.0])
    x, y = np.array([c, s]), np.array([-s, c])
    np.testing.assert_allclose(frame.axis_label("x").get_position(), o + 0.65 * x + 0.2 * y, atol=1e-12)
    np.testing.assert_allclose(frame.axis_label("y").get_position(), o + 0.65 * y - 0.2 * x, atol=1e-12)
    # z is normal to the sheet: its label keeps its place below left of O
    np.testing.assert_allclose(frame.axis_label("z").get_position(), o - 0.175, atol=1e-12)
    on_axis = FrameArtist2D(ax, "1", [1, 0, 0], [0, 1, 0], length=0.5)
    on_axis.set_data(T)
    np.testing.assert_allclose(on_axis.axis_label("x").get_position(), o + 0.65 * x, atol=1e-12)
    with pytest.raises(ValueError, match="Expected label_side to be a finite real number"):
        FrameArtist2D(ax, "1", [1, 0, 0], [0, 1, 0], length=0.5, label_side="left")


def test_robot_artist_passes_label_side_to_every_frame():
    from robotics1.dh import DHChain
    chain = DHChain([(0, 1.0, 0, 0, "R"), (0, 1.0, 0, 0, "R")])
    _, ax = plt.subplots()
    art = RobotArtist2D(ax, chain, [0.0, np.pi / 2], label_side=0.1, frame_length=0.25)
    # RF_1 at (1, 0), its x along x_w; RF_2 at (1, 1), its x along y_w
    np.testing.assert_allclose(art.frames["1"].axis_label("x").get_position(), [1.325, 0.1], atol=1e-12)
    np.testing.assert_allclose(art.frames["2"].axis_label("x").get_position(), [0.9, 1.325], atol=1e-12)
    assert all(f.label_side == 0.1 for f in art.frames.values())
