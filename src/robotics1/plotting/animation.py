"""Animations rendered offscreen and embedded, so they play in a static page.

:func:`to_html` turns a matplotlib ``FuncAnimation`` into matplotlib's
JavaScript player with every frame embedded as an image: no ffmpeg, no
kernel, no network. What a notebook stores is pinned by nbval, and a pin must
be a result, not pixels, so:

* the player's element ids, which matplotlib draws at random (``uuid4``), are
  replaced by a hash of the animation's data (frame count, timing, mode and
  the texts the code wrote into the figure, frame by frame), never of the
  frame images: the same animation gets the same ids on any machine;
* the frames themselves (base64 PNG, whose bytes depend on the rasteriser:
  freetype, antialiasing, dpi, CPU, matplotlib release) are the one thing
  ``tools/nbval_sanitize.cfg`` replaces before nbval compares;
* the output's ``text/plain`` part states the result that nbval compares:
  the frame count, the timing and each frame's caption.

Its buttons used Font Awesome icons from a CDN stylesheet; the stylesheet
link is dropped and each icon replaced by a Unicode glyph, so the player
works with no network (an open-book exam may have none).
"""

from __future__ import annotations

import hashlib
import pathlib
import re
import tempfile

import matplotlib.pyplot as plt
from matplotlib.animation import HTMLWriter

__all__ = ["to_html", "EmbeddedAnimation", "set_player_id", "offline_jshtml"]

_UUID = re.compile(r"_anim_img([0-9a-f]{32})")
_CDN_STYLESHEET = re.compile(r'<link rel="stylesheet"\s+href="https://[^"]*font-awesome[^"]*">\s*')
_GLYPHS = {  # Font Awesome 4 icon of each button -> a Unicode glyph
    "fa fa-minus": "\u2212", "fa fa-fast-backward": "\u23ee", "fa fa-step-backward": "\u23f4\u2758",
    "fa fa-play fa-flip-horizontal": "\u25c0", "fa fa-pause": "\u23f8", "fa fa-play": "\u25b6",
    "fa fa-step-forward": "\u2758\u23f5", "fa fa-fast-forward": "\u23ed", "fa fa-plus": "+",
}
_ICON = re.compile(r'<i class="(fa [^"]+)"></i>')


def offline_jshtml(html: str) -> str:
    """Drop the player's CDN stylesheet and draw its buttons with Unicode glyphs.

    Examples
    --------
    >>> offline_jshtml('<link rel="stylesheet"\\nhref="https://x.cdn/font-awesome/4.4.0/f.css">'
    ...                '<button><i class="fa fa-play"></i></button>')
    '<button>\u25b6</button>'
    """
    html = _CDN_STYLESHEET.sub("", html)

    def glyph(m):
        if m.group(1) not in _GLYPHS:
            raise ValueError(f"Expected one of matplotlib's player icons {sorted(_GLYPHS)}, got {m.group(1)!r}.")
        return _GLYPHS[m.group(1)]

    html = _ICON.sub(glyph, html)
    if "https://" in html or "http://" in html:
        raise ValueError("Expected a player that needs no network, but it still links an http(s) resource.")
    return html


def set_player_id(html: str, player_id: str) -> str:
    """Replace the random id of matplotlib's jshtml player by ``player_id``.

    ``player_id`` becomes part of element ids and of a JavaScript name, so it
    must be letters, digits and underscores.

    Examples
    --------
    >>> html = '<img id="_anim_img' + 'a' * 32 + '"> anim' + 'a' * 32 + '.play()'
    >>> set_player_id(html, "f00d")
    '<img id="_anim_imgf00d"> animf00d.play()'
    """
    if not re.fullmatch(r"\w+", player_id, flags=re.ASCII):
        raise ValueError(f"Expected a player id of letters, digits and '_', got {player_id!r}.")
    m = _UUID.search(html)
    if not m:
        raise ValueError("Expected matplotlib's jshtml player (an '_anim_img<id>' element), got other HTML.")
    return html.replace(m.group(1), player_id)


def _captions(fig) -> str:
    """The texts the code wrote as captions: figure texts and axes titles (a frame's caption)."""
    texts = list(fig.texts)
    for ax in fig.axes:
        texts += [ax.title, ax._left_title, ax._right_title]
    return " | ".join(t.get_text() for t in texts if t.get_visible() and t.get_text())


def _labels(fig) -> list[str]:
    """Every other string the code wrote into the figure (labels, annotations, legends).

    Tick labels are left out: how many ticks an axis gets depends on its
    length in pixels, hence on the dpi a frame is saved at.
    """
    out = []
    for ax in fig.axes:
        axes = [ax.xaxis, ax.yaxis] + ([ax.zaxis] if hasattr(ax, "zaxis") else [])
        out += [a.label.get_text() for a in axes]
        out += [t.get_text() for t in ax.texts]
        legend = ax.get_legend()
        if legend is not None:
            out += [t.get_text() for t in legend.get_texts()]
    return out


class _CaptionRecorder(HTMLWriter):
    """matplotlib's HTML writer, noting each frame's captions as it saves the frame."""

    def setup(self, fig, outfile, dpi=None, frame_dir=None):
        self.captions: list[str] = []
        super().setup(fig, outfile, dpi, frame_dir)

    def grab_frame(self, **savefig_kwargs):
        self.captions.append(_captions(self.fig))
        super().grab_frame(**savefig_kwargs)


class EmbeddedAnimation:
    """An animation as a notebook output: the player in ``text/html``, the result in ``text/plain``.

    Attributes
    ----------
    data : str
        The player's HTML (every frame embedded as a base64 PNG).
    n_frames : int
    interval_ms : int
        The time between frames that the player uses.
    default_mode : str
    captions : tuple of str
        Each frame's caption (figure texts and axes titles; "" if none).
    player_id : str
        The id of the player's elements: a hash of the fields above and of
        the figure's labels, never of the frame images.
    """

    def __init__(self, data, n_frames, interval_ms, default_mode, captions, player_id):
        self.data = data
        self.n_frames = n_frames
        self.interval_ms = interval_ms
        self.default_mode = default_mode
        self.captions = tuple(captions)
        self.player_id = player_id

    def _repr_html_(self):
        return self.data

    def __repr__(self):
        lines = [f"Animation: {self.n_frames} frames, {self.interval_ms} ms each, plays {self.default_mode}"
                 f" (player {self.player_id})"]
        k = 0
        while k < self.n_frames:   # a run of equal captions is one line
            j = k
            while j + 1 < self.n_frames and self.captions[j + 1] == self.captions[k]:
                j += 1
            frames = f"frame {k}" if j == k else f"frames {k}-{j}"
            lines.append(f"  {frames}: {self.captions[k] or '(no caption)'}")
            k = j + 1
        return "\n".join(lines)


def to_html(anim, default_mode: str = "once", embed_limit_mb: float = 4.0) -> EmbeddedAnimation:
    """Render ``anim`` offscreen to an embedded JavaScript player.

    Parameters
    ----------
    anim : matplotlib.animation.FuncAnimation
    default_mode : {"once", "loop", "reflect"}
        What the player does at the last frame.
    embed_limit_mb : float
        Raise ``ValueError`` beyond this size of embedded frames (matplotlib
        would warn and drop frames); keep chapter pages light (under 3 MB).

    Returns
    -------
    EmbeddedAnimation
        Leave it as a cell's last expression: the page shows the player, and
        nbval compares the frame count, timing, captions and the player's
        HTML with its frames sanitized. The figure is closed, so the notebook
        does not also show a static copy of it.

    Examples
    --------
    >>> from matplotlib.animation import FuncAnimation
    >>> fig, ax = plt.subplots(figsize=(1, 1), dpi=20)
    >>> caption = ax.set_title("")
    >>> anim = FuncAnimation(fig, lambda k: caption.set_text(f"k = {k // 2}"), frames=4, interval=100)
    >>> print(repr(to_html(anim)).split(" (player")[0])
    Animation: 4 frames, 100 ms each, plays once
    >>> print("\\n".join(repr(to_html(anim)).splitlines()[1:]))
      frames 0-1: k = 0
      frames 2-3: k = 1
    """
    if default_mode not in ("once", "loop", "reflect"):
        raise ValueError(f"Expected default_mode 'once', 'loop' or 'reflect', got {default_mode!r}.")
    fig = anim._fig
    writer = _CaptionRecorder(fps=1000 / anim._interval, embed_frames=True,
                              default_mode=default_mode, embed_limit=embed_limit_mb)
    # PNG frames: the one image format that tools/nbval_sanitize.cfg replaces.
    with tempfile.TemporaryDirectory() as tmp, plt.rc_context({"animation.frame_format": "png"}):
        path = pathlib.Path(tmp, "player.html")
        anim.save(str(path), writer=writer)
        html = path.read_text(encoding="utf-8")
    plt.close(fig)
    n_frames = html.count('] = "data:image/png;base64,')
    if n_frames != len(writer.captions):
        raise ValueError(f"Expected all {len(writer.captions)} frames under embed_limit_mb={embed_limit_mb},"
                         f" got only {n_frames} embedded: use fewer frames, a smaller figure or a lower dpi.")
    interval_ms = 1000 // writer.fps   # what matplotlib's player uses
    identity = repr((n_frames, interval_ms, default_mode, writer.captions, _labels(fig)))
    player_id = hashlib.sha256(identity.encode()).hexdigest()[:32]
    html = set_player_id(offline_jshtml(html), player_id)
    return EmbeddedAnimation(html, n_frames, int(interval_ms), default_mode, writer.captions, player_id)
