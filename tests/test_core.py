"""The numeric/symbolic dispatch, printed-value checks and the offline animation player."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
import sympy as sp
from matplotlib.animation import FuncAnimation

from robotics1._backend import backend, inputs, is_symbolic
from robotics1.validation import real
from robotics1.checks import assert_printed
from robotics1.plotting.animation import to_html
from robotics1.plotting.gears import GearTrainArtist
from robotics1.transmission import GearTrain


def test_dispatch_follows_the_inputs():
    q = sp.Symbol("q")
    assert backend(1.0, 2).name == "numeric"
    assert backend(1.0, q).name == "symbolic"
    assert is_symbolic([1.0, (2.0, sp.pi)])
    assert is_symbolic(np.array([1, q], dtype=object))
    assert not is_symbolic(np.array([1.0, 2.0]))
    assert isinstance(backend(q).matrix([[q]]), sp.Matrix)
    assert backend(0.0).matrix([[1]]).dtype == np.float64


@pytest.mark.parametrize("bad", [float("inf"), float("nan"), 1j, "1", None, True, [1.0], sp.oo, sp.I])
def test_real_refuses_what_is_not_a_finite_real(bad):
    with pytest.raises(ValueError, match="Expected x to be a finite real number"):
        real(bad, "x")
    if not isinstance(bad, list):          # a list is a vector for inputs()
        with pytest.raises(ValueError, match="Expected x"):
            inputs({"x": bad})


def test_assert_printed_tolerance_is_half_a_unit_in_the_last_place():
    assert_printed(0.35355, 0.3536, decimals=4)
    assert_printed(0.35365, 0.3536, decimals=4)          # exactly half-way passes
    with pytest.raises(AssertionError, match=r"R\[1\]: computed 0.3538"):
        assert_printed([0.1, 0.3538], [0.1, 0.3536], decimals=4, name="R")
    assert_printed(sp.Rational(71, 250), 0.284, decimals=3)
    with pytest.raises(ValueError, match="computed shape"):
        assert_printed([1, 2], [1, 2, 3], decimals=0)
    with pytest.raises(ValueError, match="Expected value to be a number"):
        assert_printed(sp.Symbol("x"), 1.0, decimals=0)


def _player(frames=5):
    fig, ax = plt.subplots(figsize=(2, 2), dpi=30)
    (line,) = ax.plot([], [])
    ax.set_xlim(0, frames)
    anim = FuncAnimation(fig, lambda k: line.set_data([0, k], [0, k]), frames=frames)
    return to_html(anim).data


def test_animation_player_is_offline_and_deterministic():
    first, second = _player(), _player()
    assert first == second                      # no random ids: nbval can pin it
    assert "http://" not in first and "https://" not in first
    assert "fa fa-" not in first                # icons are glyphs, not a CDN font
    assert first.count("data:image/png;base64,") == 5  # every frame embedded
    assert len(plt.get_fignums()) == 0          # the figure was closed


def test_gear_artist_turns_each_gear_with_its_signed_ratio():
    train = GearTrain([0.5, 40, 10])
    fig, ax = plt.subplots()
    artist = GearTrainArtist(ax, train)
    angles = artist.angles_for(0.1)
    assert np.allclose(angles, [2.0, -0.025, 0.1])
    artist.set_angles(angles)
    x, y = artist.spokes[0].get_data()
    assert np.isclose(np.arctan2(y[1] - y[0], x[1] - x[0]), 2.0)
    with pytest.raises(ValueError, match="Expected 3 angles, one per gear"):
        artist.set_angles([0.0, 1.0])
    plt.close(fig)


def test_assert_printed_tolerance_is_not_larger_than_half_a_unit():
    """A value 1.2 half-units off fails: a doubled tolerance would let it pass."""
    for decimals in (0, 3, 4):
        half = 0.5 * 10.0 ** -decimals
        assert_printed(half, 0.0, decimals=decimals)                     # on the edge: passes
        with pytest.raises(AssertionError, match="does not match the printed"):
            assert_printed(1.2 * half, 0.0, decimals=decimals)
        with pytest.raises(AssertionError):
            assert_printed([0.0, -1.2 * half], [0.0, 0.0], decimals=decimals)
    with pytest.raises(AssertionError):                                  # the slack is 1e-12, not more
        assert_printed(0.5e-4 + 1e-11, 0.0, decimals=4)
