"""Every PNG the book stores says its smallest font size (robotics1.plotting.pngmeta, issue 11).

The figure outputs (through the IPython formatter the package registers) and
every animation frame (to_html, as 256-colour palette PNG) carry the tEXt
chunk robotics1:min-text-pt and their dpi, from which the browser test
computes the smallest text height on the page.
"""

import base64
import io
import re

import matplotlib.pyplot as plt
import PIL.Image
import pytest
from matplotlib.animation import FuncAnimation
from matplotlib.figure import Figure

from robotics1.plotting.animation import to_html
from robotics1.plotting.pngmeta import (FONT_CHUNK, add_text_chunk, enable_in_ipython, figure_png,
                                        min_text_pt, palette_png, png_text)

FRAME = re.compile(r'frames\[\d+\] = "data:image/png;base64,([^"]*)"')


def figure(dpi=40, tick=7.5, label=12):
    fig, ax = plt.subplots(figsize=(2, 1.5), dpi=dpi)
    ax.plot([0, 1], [0, 1])
    ax.set_xlabel("$x$ (m)", fontsize=label)
    ax.tick_params(labelsize=tick)
    return fig


def test_min_text_pt_is_the_smallest_drawn_text():
    fig = figure(tick=7.5, label=12)
    assert min_text_pt(fig) == 7.5
    fig.axes[0].set_xticks([])
    fig.axes[0].set_yticks([])   # no tick labels drawn: the axis label is the smallest
    assert min_text_pt(fig) == 12
    fig.text(0.5, 0.5, "", fontsize=3)          # empty: not drawn
    fig.text(0.5, 0.5, "hidden", fontsize=4).set_visible(False)
    assert min_text_pt(fig) == 12
    fig.axes[0].annotate("a", (0.5, 0.5), fontsize=9)   # an Annotation is a Text
    assert min_text_pt(fig) == 9
    plt.close(fig)


def test_min_text_pt_counts_3d_tick_labels():
    fig = plt.figure(figsize=(2, 2), dpi=40)
    ax = fig.add_subplot(projection="3d")
    ax.set_xlabel("x", fontsize=14)
    ax.tick_params(labelsize=6)
    assert min_text_pt(fig) == 6
    plt.close(fig)


def test_recording_leaves_text_draw_as_it_was():
    import matplotlib.text
    before = matplotlib.text.Text.draw
    min_text_pt(figure())
    assert matplotlib.text.Text.draw is before


def test_figure_png_is_the_inline_png_with_the_chunk():
    from IPython.core.pylabtools import print_figure
    fig = figure(dpi=40, tick=8)
    png = figure_png(fig)
    assert png_text(png)[FONT_CHUNK] == "8"
    plain = print_figure(fig, "png", bbox_inches="tight")
    img, ref = PIL.Image.open(io.BytesIO(png)), PIL.Image.open(io.BytesIO(plain))
    assert img.size == ref.size and round(img.info["dpi"][0]) == 40
    assert img.tobytes() == ref.tobytes()   # same pixels: only the chunk was added
    plt.close(fig)
    assert figure_png(Figure()) is None      # an empty figure shows nothing, as inline


def test_figure_without_text_says_inf():
    fig = figure()
    fig.axes[0].axis("off")
    assert png_text(figure_png(fig))[FONT_CHUNK] == "inf"
    plt.close(fig)


def test_add_text_chunk_rejects_other_data():
    with pytest.raises(ValueError, match="PNG"):
        add_text_chunk(b"GIF89a", "k", "v")


def test_palette_png_keeps_dpi_text_and_look():
    fig = figure(dpi=50)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", metadata={"Title": "t"})
    plt.close(fig)
    rgba = buf.getvalue()
    out = palette_png(rgba, min_pt=9.5)
    img = PIL.Image.open(io.BytesIO(out))
    assert img.mode == "P" and len(img.getpalette()) // 3 <= 256
    assert round(img.info["dpi"][0]) == 50
    assert png_text(out)[FONT_CHUNK] == "9.5" and png_text(out)["Title"] == "t"
    assert len(out) < len(rgba)
    ref = PIL.Image.open(io.BytesIO(rgba)).convert("RGB")
    diff = max(abs(a - b) for a, b in zip(img.convert("RGB").tobytes(), ref.tobytes()))
    assert diff <= 48   # 256 colours: close everywhere, no colour lost
    with pytest.raises(ValueError, match="256"):
        palette_png(rgba, colors=64)


def test_animation_frames_are_palette_png_with_the_chunk():
    fig, ax = plt.subplots(figsize=(1.5, 1.5), dpi=30)
    ax.tick_params(labelsize=6.5)
    title = ax.set_title("", fontsize=10)
    anim = FuncAnimation(fig, lambda k: title.set_text(f"k = {k}"), frames=3, interval=100)
    frames = [base64.b64decode(f.replace("\n", "")) for f in FRAME.findall(to_html(anim).data)]
    assert len(frames) == 3
    for data in frames:
        img = PIL.Image.open(io.BytesIO(data))
        assert img.mode == "P" and round(img.info["dpi"][0]) == 30
        assert png_text(data)[FONT_CHUNK] == "6.5"


class _Shell:
    """Not an IPython shell (no display formatter)."""


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _png_of(shell, fig):
    data, _ = shell.display_formatter.format(fig)
    png = data["image/png"]
    return base64.b64decode(png) if isinstance(png, str) else png


def test_formatter_is_used_under_ipython():
    """With the inline backend's formatter registered first (as when it activates), a Figure's PNG is ours."""
    from IPython.core.interactiveshell import InteractiveShell
    from IPython.core.pylabtools import select_figure_formats
    from matplotlib_inline.backend_inline import configure_inline_support
    shell = InteractiveShell.instance()
    try:
        select_figure_formats(shell, {"png"})              # what matplotlib-inline does when it activates
        assert FONT_CHUNK not in png_text(_png_of(shell, figure()))
        assert enable_in_ipython(shell)
        assert png_text(_png_of(shell, figure(tick=7)))[FONT_CHUNK] == "7"
        select_figure_formats(shell, {"png"})              # the inline backend, activated later...
        shell.events.trigger("post_run_cell", None)        # ...is undone at the end of that cell
        assert png_text(_png_of(shell, figure(tick=7)))[FONT_CHUNK] == "7"
        select_figure_formats(shell, {"png"})
        shell.events.trigger("pre_execute")                # or before the next cell runs
        assert png_text(_png_of(shell, figure(tick=7)))[FONT_CHUNK] == "7"
        assert enable_in_ipython(shell)                    # again: one hook per event, not two
        assert sum(getattr(c, "__name__", "") == "robotics1_keep_figure_png"
                   for c in shell.events.callbacks["pre_execute"]) == 1
        configure_inline_support.current_backend = "inline"
        configure_inline_support(shell, "inline")          # a later `%matplotlib inline` keeps ours
        assert png_text(_png_of(shell, figure(tick=7)))[FONT_CHUNK] == "7"
    finally:
        InteractiveShell.clear_instance()
        del configure_inline_support.current_backend
        plt.switch_backend("agg")


def test_enable_outside_ipython_does_nothing():
    assert enable_in_ipython(_Shell()) is False
    assert enable_in_ipython() is False                     # pytest is not IPython
