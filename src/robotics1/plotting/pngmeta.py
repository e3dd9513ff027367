"""The PNGs the book stores say how small their text is, so a test can check it is legible.

Every PNG that a chapter stores (a figure output, each frame of an embedded
animation) carries a PNG ``tEXt`` chunk named ``robotics1:min-text-pt``
(:data:`FONT_CHUNK`): the smallest font size, in points, of the texts drawn
into it (titles, labels, tick labels, legends, annotations; hidden or empty
texts do not count; ``inf`` if it has none), and its dpi in the standard
``pHYs`` chunk. The browser test of issue 11 turns the two into the height of
the smallest text on the page, ``pt / 72 * dpi * displayed / natural width``,
and asks for at least 11 CSS px at 1280 px.

The size is that of the texts actually drawn into that image, recorded while
matplotlib draws it (no second draw): the tick labels of that draw included,
none of the stale tick objects an axis keeps for reuse.

Figure outputs need no change in a notebook: the tool that stores them
(``./run refresh``, ``tools/refresh.py``) calls :func:`enable_in_ipython` in
each kernel at start-up (importing :mod:`robotics1.plotting` does nothing of
the kind), which registers :func:`figure_png` as the ``image/png`` formatter of
matplotlib ``Figure`` objects (what ``plt.show()``, the inline backend's
end-of-cell display and a cell ending in ``fig`` use), after the inline
backend's own registration. Animation frames are written by
:func:`robotics1.plotting.animation.to_html` with :func:`palette_png`.
"""

from __future__ import annotations

import contextlib
import io
import math
import struct
import zlib

import matplotlib.text
import PIL.Image
import PIL.PngImagePlugin

__all__ = ["FONT_CHUNK", "min_text_pt", "recording_text_sizes", "add_text_chunk", "png_text",
           "figure_png", "palette_png", "enable_in_ipython"]

#: The key of the PNG ``tEXt`` chunk that holds the smallest font size, in points.
FONT_CHUNK = "robotics1:min-text-pt"
_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


class _TextSizes:
    """The font sizes (pt) of the texts drawn while it records."""

    def __init__(self):
        self.sizes: list[float] = []

    def min(self) -> float:
        """The smallest size drawn, ``inf`` if no text was drawn."""
        return min(self.sizes, default=math.inf)


_recorders: list[_TextSizes] = []
_original_draw = matplotlib.text.Text.draw


def _recording_draw(self, renderer):
    # what Text.draw itself skips (hidden, empty) is not drawn, hence not counted
    if self.get_visible() and self.get_text() != "":
        for r in _recorders:
            r.sizes.append(float(self.get_fontsize()))
    return _original_draw(self, renderer)


@contextlib.contextmanager
def recording_text_sizes():
    """Record the font size of every text matplotlib draws inside the ``with`` block.

    Yields an object whose ``min()`` is the smallest size in points (``inf``
    if nothing was drawn). Texts of subclasses (annotations, 3D axes' labels)
    are drawn through ``Text.draw`` and count too.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots(figsize=(2, 2), dpi=50)
    >>> _ = ax.set_title("t", fontsize=14); _ = ax.tick_params(labelsize=7)
    >>> with recording_text_sizes() as sizes:
    ...     fig.canvas.draw()
    >>> sizes.min(), max(sizes.sizes)
    (7.0, 14.0)
    >>> plt.close(fig)
    """
    recorder = _TextSizes()
    if not _recorders:
        matplotlib.text.Text.draw = _recording_draw
    _recorders.append(recorder)
    try:
        yield recorder
    finally:
        _recorders.remove(recorder)
        if not _recorders:
            matplotlib.text.Text.draw = _original_draw


def min_text_pt(fig) -> float:
    """The smallest font size, in points, of the visible non-empty texts of ``fig`` (after a draw).

    Tick labels are included (the draw makes them); ``inf`` for a figure without text.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots(figsize=(2, 2), dpi=50)
    >>> _ = ax.set_xlabel("x", fontsize=12); _ = ax.tick_params(labelsize=9)
    >>> min_text_pt(fig)
    9.0
    >>> _ = ax.axis("off"); min_text_pt(fig)   # hidden axes: their labels do not count
    inf
    >>> plt.close(fig)
    """
    with recording_text_sizes() as sizes:
        fig.canvas.draw()
    return sizes.min()


def _chunks(png: bytes):
    if png[:8] != _PNG_SIGNATURE:
        raise ValueError("Expected PNG bytes (the PNG signature), got other data.")
    pos = 8
    while pos + 8 <= len(png):
        length, kind = struct.unpack(">I4s", png[pos:pos + 8])
        yield pos, kind, png[pos + 8:pos + 8 + length]
        pos += 12 + length


def add_text_chunk(png: bytes, key: str, value: str) -> bytes:
    """``png`` with a ``tEXt`` chunk ``key``/``value`` (Latin-1) before its image data.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> buf = io.BytesIO(); plt.imsave(buf, [[0.0, 1.0]], format="png")
    >>> png_text(add_text_chunk(buf.getvalue(), "k", "v"))["k"]
    'v'
    """
    body = key.encode("latin-1") + b"\0" + value.encode("latin-1")
    chunk = struct.pack(">I", len(body)) + b"tEXt" + body + struct.pack(">I", zlib.crc32(b"tEXt" + body))
    for pos, kind, _ in _chunks(png):
        if kind == b"IDAT":
            return png[:pos] + chunk + png[pos:]
    raise ValueError("Expected a PNG with image data (an IDAT chunk), got none.")


def png_text(png: bytes) -> dict[str, str]:
    """The ``tEXt`` chunks of ``png``, as a dict."""
    out = {}
    for _, kind, body in _chunks(png):
        if kind == b"tEXt":
            key, _, value = body.partition(b"\0")
            out[key.decode("latin-1")] = value.decode("latin-1")
    return out


def _format_pt(pt: float) -> str:
    return "inf" if math.isinf(pt) else f"{pt:g}"


def figure_png(fig, **print_figure_kwargs) -> bytes | None:
    """The PNG of ``fig`` as the inline backend makes it, with its :data:`FONT_CHUNK`.

    Saved by IPython's ``print_figure`` (the inline backend's PNG route: the
    figure's dpi and face colour, ``bbox_inches="tight"`` unless
    ``print_figure_kwargs`` say otherwise), so the figure looks as it did
    without this module. ``None`` for a figure with nothing in it (as the
    inline backend).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots(figsize=(2, 2), dpi=50)
    >>> _ = ax.tick_params(labelsize=8.5)
    >>> png_text(figure_png(fig))[FONT_CHUNK]
    '8.5'
    >>> plt.close(fig)
    """
    from IPython.core.pylabtools import print_figure

    kwargs = {"bbox_inches": "tight", **print_figure_kwargs}
    with recording_text_sizes() as sizes:
        png = print_figure(fig, "png", **kwargs)
    if png is None:
        return None
    return add_text_chunk(png, FONT_CHUNK, _format_pt(sizes.min()))


def palette_png(png: bytes, min_pt: float | None = None, colors: int = 256) -> bytes:
    """``png`` re-encoded as a palette PNG of ``colors`` colours, its dpi and text chunks kept.

    A frame of a matplotlib figure (flat colours, antialiased edges) loses
    nothing visible at 256 colours and is about 2.5 times smaller than the
    RGBA PNG matplotlib writes; fewer colours discolour the thin axes lines
    and 256 is a PNG palette's most, so ``colors`` is 256. ``min_pt``, if given, is written as
    :data:`FONT_CHUNK`. An opaque image is quantized from its RGB (median cut,
    no dithering, so flat areas stay flat); one with transparency keeps it
    (fast octree on RGBA).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots(figsize=(2, 2), dpi=50)
    >>> buf = io.BytesIO(); fig.savefig(buf, format="png"); plt.close(fig)
    >>> out = palette_png(buf.getvalue(), min_pt=10)
    >>> img = PIL.Image.open(io.BytesIO(out))
    >>> img.mode, round(img.info["dpi"][0]), png_text(out)[FONT_CHUNK]
    ('P', 50, '10')
    """
    if colors != 256:
        raise ValueError(f"Expected colors=256 (fewer discolour the axes lines), got {colors!r}.")
    img = PIL.Image.open(io.BytesIO(png))
    info = PIL.PngImagePlugin.PngInfo()
    for key, value in png_text(png).items():
        if key != FONT_CHUNK:
            info.add_text(key, value)
    if min_pt is not None:
        info.add_text(FONT_CHUNK, _format_pt(min_pt))
    elif FONT_CHUNK in png_text(png):
        info.add_text(FONT_CHUNK, png_text(png)[FONT_CHUNK])
    if img.mode in ("RGBA", "LA") and img.getchannel("A").getextrema()[0] < 255:
        out_img = img.convert("RGBA").quantize(colors, method=PIL.Image.Quantize.FASTOCTREE,
                                               dither=PIL.Image.Dither.NONE)
    else:
        out_img = img.convert("RGB").quantize(colors, method=PIL.Image.Quantize.MEDIANCUT,
                                              dither=PIL.Image.Dither.NONE)
    kwargs = {"dpi": img.info["dpi"]} if "dpi" in img.info else {}
    out = io.BytesIO()
    out_img.save(out, format="PNG", optimize=True, pnginfo=info, **kwargs)
    return out.getvalue()


def _inline_print_figure_kwargs(shell) -> dict:
    """The inline backend's configured ``print_figure_kwargs`` (``bbox_inches="tight"`` by default)."""
    try:
        from matplotlib_inline.backend_inline import InlineBackend
    except ImportError:
        return {"bbox_inches": "tight"}
    return dict(InlineBackend.instance(parent=shell).print_figure_kwargs)


def enable_in_ipython(shell=None) -> bool:
    """Make IPython show matplotlib figures as PNG with their :data:`FONT_CHUNK`.

    Called explicitly, by the tool that stores the chapters' outputs
    (``tools/refresh.py``, at each kernel's start-up) or by a notebook or
    test that wants it (importing :mod:`robotics1.plotting` does not); does
    nothing outside IPython (returns False); calling it again is harmless. The inline
    backend registers its own ``image/png`` formatter for ``Figure`` when it
    activates, which may come later (when the backend is first used, or,
    when it activates inside an import, after the cell has run), and would
    replace this one: so this one is put back before each cell runs and
    after each cell, wherever another PNG formatter for figures took its
    place (a user who removes the PNG format altogether keeps that choice).
    The PNG is made as the inline backend makes it (its configured
    ``print_figure_kwargs``, ``bbox_inches="tight"`` by default).
    """
    if shell is None:
        try:
            from IPython import get_ipython
        except ImportError:
            return False
        shell = get_ipython()
    if shell is None or not hasattr(shell, "display_formatter"):
        return False
    import matplotlib.pyplot as plt
    from matplotlib.figure import Figure

    # Activate the backend now, so that matplotlib-inline registers its formatter before this
    # one (or, when it defers that to the end of the cell, before keep_ours runs there).
    plt._get_backend_mod()
    formatter = shell.display_formatter.formatters["image/png"]

    def show_png(fig):
        return figure_png(fig, **_inline_print_figure_kwargs(shell))

    def keep_ours(*args):
        current = formatter.type_printers.get(Figure)
        if current is not None and getattr(current, "__name__", "") != show_png.__name__:
            formatter.for_type(Figure, show_png)

    show_png.__name__ = "robotics1_figure_png"
    for event in ("pre_execute", "post_run_cell"):
        for callback in list(shell.events.callbacks.get(event, [])):
            if getattr(callback, "__name__", "") == "robotics1_keep_figure_png":
                shell.events.unregister(event, callback)
    keep_ours.__name__ = "robotics1_keep_figure_png"
    formatter.for_type(Figure, show_png)
    formatter.enabled = True
    shell.events.register("pre_execute", keep_ours)
    shell.events.register("post_run_cell", keep_ours)
    return True
