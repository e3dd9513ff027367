"""Animations rendered offscreen and embedded, so they play in a static page.

:func:`to_html` turns a matplotlib ``FuncAnimation`` into matplotlib's
JavaScript player with every frame embedded as an image: no ffmpeg, no
kernel, no network. Two things of matplotlib's player are changed:

* its element ids, which matplotlib draws at random (``uuid4``), are replaced
  by a hash of the frames, so the stored notebook output is identical on every
  run and nbval can pin it;
* its buttons use Font Awesome icons from a CDN stylesheet; the stylesheet
  link is dropped and each icon replaced by a Unicode glyph, so the player
  works with no network (an open-book exam may have none).
"""

from __future__ import annotations

import hashlib
import re

import matplotlib.pyplot as plt

__all__ = ["to_html", "deterministic_jshtml", "offline_jshtml"]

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


def deterministic_jshtml(html: str) -> str:
    """Replace the random player id in matplotlib's jshtml by a content hash.

    Examples
    --------
    >>> html = '<img id="_anim_img' + 'a' * 32 + '"> anim' + 'a' * 32 + '.play()'
    >>> out = deterministic_jshtml(html)
    >>> 'a' * 32 in out, out == deterministic_jshtml(html)
    (False, True)
    """
    m = _UUID.search(html)
    if not m:
        raise ValueError("Expected matplotlib's jshtml player (an '_anim_img<id>' element), got other HTML.")
    random_id = m.group(1)
    stable = hashlib.sha256(html.replace(random_id, "").encode()).hexdigest()[:32]
    return html.replace(random_id, stable)


def to_html(anim, default_mode: str = "once", embed_limit_mb: float = 4.0):
    """Render ``anim`` offscreen to an embedded JavaScript player.

    Parameters
    ----------
    anim : matplotlib.animation.FuncAnimation
    default_mode : {"once", "loop", "reflect"}
        What the player does at the last frame.
    embed_limit_mb : float
        Refuse (matplotlib warns and truncates) beyond this size; keep chapter
        pages light (under 3 MB in all).

    Returns
    -------
    IPython.display.HTML
        Leave it as a cell's last expression. The figure is closed, so the
        notebook does not also show a static copy of it.
    """
    from IPython.display import HTML

    if default_mode not in ("once", "loop", "reflect"):
        raise ValueError(f"Expected default_mode 'once', 'loop' or 'reflect', got {default_mode!r}.")
    with plt.rc_context({"animation.embed_limit": embed_limit_mb}):
        html = anim.to_jshtml(default_mode=default_mode)
    plt.close(anim._fig)
    return HTML(deterministic_jshtml(offline_jshtml(html)))
