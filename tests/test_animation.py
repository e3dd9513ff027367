"""Animation pins are results, not pixels (robotics1.plotting.animation + tools/nbval_sanitize.cfg).

An animation rendered under matplotlib's defaults and under the deliberately
different rasterisation of tools/perturbed/matplotlibrc has other frame
bytes, but what nbval compares (text/plain, and text/html after the
project's sanitizers) is the same.
"""

import pathlib
import re

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.animation import FuncAnimation

from robotics1.plotting.animation import EmbeddedAnimation, set_player_id, to_html
from notebook_files import sanitized

ROOT = pathlib.Path(__file__).resolve().parent.parent
PERTURBED_RC = ROOT / "tools" / "perturbed" / "matplotlibrc"
FRAME = re.compile(r'frames\[\d+\] = "data:image/png;base64,([^"]*)"')


def animation(n=4, caption=lambda k: f"$\\theta = {10 * k}°$ about $z$", dpi=30, interval=100):
    fig, ax = plt.subplots(figsize=(1.5, 1.5), dpi=dpi)
    ax.set_xlim(-1, 1)
    ax.set_ylim(-1, 1)
    ax.set_xlabel("$x$")
    (line,) = ax.plot([], [], lw=2)
    text = fig.text(0.05, 0.9, "")

    def update(k):
        a = np.radians(10 * k)
        line.set_data([0, np.cos(a)], [0, np.sin(a)])
        text.set_text(caption(k))
        return line, text

    return FuncAnimation(fig, update, frames=n, interval=interval, blit=False)


def test_result_is_in_text_plain():
    out = to_html(animation(n=3))
    assert isinstance(out, EmbeddedAnimation)
    assert out.n_frames == 3 and out.captions == ("$\\theta = 0°$ about $z$", "$\\theta = 10°$ about $z$",
                                                  "$\\theta = 20°$ about $z$")
    lines = repr(out).splitlines()
    assert lines[0] == f"Animation: 3 frames, 100 ms each, plays once (player {out.player_id})"
    assert lines[1:] == ["  frame 0: $\\theta = 0°$ about $z$", "  frame 1: $\\theta = 10°$ about $z$",
                         "  frame 2: $\\theta = 20°$ about $z$"]
    assert out._repr_html_() is out.data and len(plt.get_fignums()) == 0


def test_pins_do_not_depend_on_the_rasteriser():
    """The frames differ under another rasterisation; nothing that nbval compares does."""
    default = to_html(animation())
    with matplotlib.rc_context(fname=str(PERTURBED_RC)):
        perturbed = to_html(animation())
    frames_default, frames_perturbed = FRAME.findall(default.data), FRAME.findall(perturbed.data)
    assert len(frames_default) == len(frames_perturbed) == 4
    assert all(a != b for a, b in zip(frames_default, frames_perturbed))   # every frame's pixels differ
    assert default.data != perturbed.data
    assert sanitized(default.data) == sanitized(perturbed.data)            # what nbval compares does not
    assert repr(default) == repr(perturbed)
    assert "base64" not in sanitized(default.data).replace("base64,FRAME", "")  # no image byte is left
    assert sanitized(default.data).count('"data:image/png;base64,FRAME"') == 4  # the frame count is


def test_player_ids_follow_the_animations_data_not_its_pixels():
    a, b = to_html(animation()), to_html(animation(dpi=20))            # other pixels, same animation
    assert a.player_id == b.player_id and f"_anim_img{a.player_id}" in a.data
    others = [to_html(animation(caption=lambda k: f"step {k}")), to_html(animation(n=3)),
              to_html(animation(interval=50))]
    ids = {a.player_id} | {o.player_id for o in others}
    assert len(ids) == 4                                              # another animation, another id


def test_truncated_animation_is_an_error():
    # how many frames fit before the limit is matplotlib's: 0 in 3.11 (it checks before adding a frame),
    # 1 in 3.10 (after; the newest on Python 3.10); either way the truncation is an error that says so
    with pytest.raises(ValueError, match=r"Expected all 4 frames under embed_limit_mb=0.001, got only [01] embedded"):
        to_html(animation(), embed_limit_mb=0.001)
    anim = animation()
    with pytest.raises(ValueError, match="Expected default_mode"):
        to_html(anim, default_mode="bounce")
    assert to_html(anim).n_frames == 4


def test_player_id_is_checked():
    with pytest.raises(ValueError, match="Expected a player id of letters"):
        set_player_id('<img id="_anim_img' + "a" * 32 + '">', "a-b")
    with pytest.raises(ValueError, match="Expected matplotlib's jshtml player"):
        set_player_id("<div></div>", "ab")


def test_player_is_accessible():
    """The player's image has an alt text (the author's, or a default) and its slider a name."""
    default = to_html(animation(n=2))
    assert '" alt="An animation of 2 frames (Play, or step through them with the slider)">' in default.data
    assert default.data.count('aria-label="Frame"') == 1
    mine = to_html(animation(n=2), alt="A bar turning about z")
    assert 'alt="A bar turning about z"' in mine.data and mine.player_id != default.player_id
    with pytest.raises(ValueError, match="Expected an alt text"):
        to_html(animation(n=2), alt=" ")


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
