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

Each frame is a 256-colour palette PNG (about 2.5 times smaller than the RGBA
PNG matplotlib writes; fewer colours discolour the axes) carrying its dpi and
its smallest font size (:mod:`robotics1.plotting.pngmeta`), so that the
browser tests can check its text is legible where the page shows it.

Its buttons used Font Awesome icons from a CDN stylesheet; the stylesheet
link is dropped and each icon replaced by a Unicode glyph, so the player
works with no network (an open-book exam may have none). Its image gets an
alt text and its frame slider a name, for screen readers. It starts (and
decodes its frames) once the page has loaded, not before: decoding every frame
of every player held back the page's load event by about half a second.
"""

from __future__ import annotations

import base64
import contextlib
import hashlib
import html as html_escape
import io
import pathlib
import re
import tempfile

import matplotlib.pyplot as plt
from matplotlib.animation import HTMLWriter

from .pngmeta import palette_png, recording_text_sizes

__all__ = ["to_html", "EmbeddedAnimation", "set_player_id", "offline_jshtml", "accessible_jshtml",
           "start_after_load"]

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


# matplotlib's player starts in a zero timeout, before the page's load event
_START = re.compile(r"/\* set a timeout to make sure all the above elements are created before\s+"
                    r"the object is initialized\. \*/\s+setTimeout\(function\(\) \{\n(.*?)\n\s*\}, 0\);",
                    flags=re.DOTALL)


def start_after_load(html: str) -> str:
    """Start matplotlib's player once the page has loaded (at once if it already has).

    matplotlib's player creates an image for each embedded frame as soon as
    its script runs, and the page's load event waits until all of them are
    decoded. Started on ``load`` instead, the frames are decoded after the
    page is shown; in JupyterLab, where an output arrives after the page has
    loaded, the player starts at once.

    Examples
    --------
    >>> html = ("/* set a timeout to make sure all the above elements are created before\\n"
    ...         "   the object is initialized. */\\n    setTimeout(function() {\\n        go();\\n    }, 0);")
    >>> print(start_after_load(html))
    /* start once the page has loaded (its load event does not wait for the frames) */
        var start = function() {
            go();
        };
        if (document.readyState === "complete") setTimeout(start, 0);
        else window.addEventListener("load", start);
    """
    found = _START.findall(html)
    if len(found) != 1:
        raise ValueError(f"Expected matplotlib's jshtml player (one start in a timeout), got {len(found)}.")
    return _START.sub(lambda m: (
        # a statement of its own ("var"): the line before it, a frame, ends with no ";"
        "/* start once the page has loaded (its load event does not wait for the frames) */\n"
        "    var start = function() {\n" + m.group(1) + "\n    };\n"
        '    if (document.readyState === "complete") setTimeout(start, 0);\n'
        '    else window.addEventListener("load", start);'), html)


_IMG = re.compile(r'<img id="_anim_img(\w+)">')
_SLIDER = 'type="range" class="anim-slider"'


def accessible_jshtml(html: str, alt: str) -> str:
    """Give the player's image an alt text and its frame slider a name.

    Examples
    --------
    >>> accessible_jshtml('<img id="_anim_imgab"><input id="s" type="range" class="anim-slider">', 'A "turn"')
    '<img id="_anim_imgab" alt="A &quot;turn&quot;"><input id="s" type="range" class="anim-slider" aria-label="Frame">'
    """
    if not alt.strip():
        raise ValueError(f"Expected an alt text saying what the animation shows, got {alt!r}.")
    if len(_IMG.findall(html)) != 1 or html.count(_SLIDER) != 1:
        raise ValueError("Expected matplotlib's jshtml player (one image, one frame slider), got other HTML.")
    html = _IMG.sub(lambda m: f'<img id="_anim_img{m.group(1)}" alt="{html_escape.escape(alt)}">', html)
    return html.replace(_SLIDER, _SLIDER + ' aria-label="Frame"')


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


@contextlib.contextmanager
def _no_idle_draw(canvas):
    """Skip the canvas draw that ``Animation.save`` requests after each frame update.

    The writer's ``savefig`` draws the whole figure anew for every frame, so
    the idle draw before it is the same rendering done twice (about half of
    the time of an animation cell).
    """
    canvas.draw_idle = lambda *args, **kwargs: None   # an instance attribute, shadowing the method
    try:
        yield
    finally:
        del canvas.draw_idle


class _CaptionRecorder(HTMLWriter):
    """matplotlib's HTML writer (embedded frames), noting each frame's captions as it saves the frame.

    Each frame is a 256-colour palette PNG (about 2.5 times smaller than
    matplotlib's RGBA PNG) with its dpi and the smallest font size drawn into
    it (:data:`robotics1.plotting.pngmeta.FONT_CHUNK`).
    """

    def setup(self, fig, outfile, dpi=None, frame_dir=None):
        self.captions: list[str] = []
        super().setup(fig, outfile, dpi, frame_dir)

    def grab_frame(self, **savefig_kwargs):
        # HTMLWriter.grab_frame's embedded branch, with the frame re-encoded before it counts
        self.captions.append(_captions(self.fig))
        if self._hit_limit:
            return
        buf = io.BytesIO()
        with recording_text_sizes() as sizes:
            self.fig.savefig(buf, format="png", dpi=self.dpi, **savefig_kwargs)
        data64 = base64.encodebytes(palette_png(buf.getvalue(), min_pt=sizes.min())).decode("ascii")
        self._total_bytes += len(data64)
        if self._total_bytes >= self._bytes_limit:
            self._hit_limit = True   # to_html raises: fewer frames embedded than captions
        else:
            self._saved_frames.append(data64)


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


def to_html(anim, default_mode: str = "once", embed_limit_mb: float = 4.0,
            alt: str | None = None) -> EmbeddedAnimation:
    """Render ``anim`` offscreen to an embedded JavaScript player.

    Parameters
    ----------
    anim : matplotlib.animation.FuncAnimation
    default_mode : {"once", "loop", "reflect"}
        What the player does at the last frame.
    embed_limit_mb : float
        Raise ``ValueError`` beyond this size of embedded frames (matplotlib
        would warn and drop frames); keep chapter pages light (under 3 MB).
    alt : str, optional
        The player image's alt text: what the animation shows, in a sentence
        (not the answer it animates to: the alt is read with the solutions
        closed). By default "An animation of N frames ...", which says
        nothing of its content.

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
    with tempfile.TemporaryDirectory() as tmp, plt.rc_context({"animation.frame_format": "png"}), \
            _no_idle_draw(fig.canvas):
        path = pathlib.Path(tmp, "player.html")
        anim.save(str(path), writer=writer)
        html = path.read_text(encoding="utf-8")
    plt.close(fig)
    n_frames = html.count('] = "data:image/png;base64,')
    if n_frames != len(writer.captions):
        raise ValueError(f"Expected all {len(writer.captions)} frames under embed_limit_mb={embed_limit_mb},"
                         f" got only {n_frames} embedded: use fewer frames, a smaller figure or a lower dpi.")
    interval_ms = 1000 // writer.fps   # what matplotlib's player uses
    if alt is None:
        alt = f"An animation of {n_frames} frames (Play, or step through them with the slider)"
    identity = repr((n_frames, interval_ms, default_mode, writer.captions, _labels(fig), alt))
    player_id = hashlib.sha256(identity.encode()).hexdigest()[:32]
    html = set_player_id(start_after_load(accessible_jshtml(offline_jshtml(html), alt)), player_id)
    return EmbeddedAnimation(html, n_frames, int(interval_ms), default_mode, writer.captions, player_id)
