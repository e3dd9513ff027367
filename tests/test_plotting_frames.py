"""Tests of robotics1.plotting.frames: the drawn geometry equals the pose."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import sympy as sp  # noqa: E402

from robotics1.plotting.frames import (  # noqa: E402
    CylinderArtist, FrameArtist, make_3d_axes, plot_cylinder, plot_frame, plot_ground, pose_array)
from robotics1.rotations import rot_x, rot_z  # noqa: E402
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
