"""Figures for ipywidgets controls, redrawn in place.

A widget cell that builds a new figure on every slider change spends most of
its time making the figure and, through the inline backend, drawing it twice
(``bbox_inches="tight"`` measures the drawing before drawing it again).
:class:`LiveFigure` instead keeps one figure, outside pyplot (so the inline
backend never shows a copy of it), and shows it as an ``ipywidgets.Image``:
the callback moves the artists (their ``set_data``) and calls
:meth:`LiveFigure.redraw`, which draws once, into a crop fixed at the first
draw, and sends the PNG to the image widget. :class:`Layer` holds the
artists that a drawing function adds to an axes, so that a part of the
figure that cannot be moved (a workspace whose limits changed, a different
number of robots) is replaced alone.

In a notebook: build the figure and the callback once (in a function, so
that later cells cannot rebind what the callback uses), pass the callback to
``ipywidgets.interact`` as usual, and leave ``live.widget`` as the cell's last
expression (the figure shows below the sliders and what the callback prints).

Examples
--------
>>> import numpy as np
>>> from robotics1.plotting.frames import FrameArtist, make_3d_axes
>>> live = LiveFigure(figsize=(3, 2.5), dpi=60)
>>> ax = make_3d_axes(live.fig.add_subplot(projection="3d"))
>>> frame = FrameArtist(ax, label="b")
>>> png = live.redraw()
>>> png[:8] == b"\\x89PNG\\r\\n\\x1a\\n"
True
>>> _ = frame.set_data(np.diag([1.0, -1.0, -1.0]))
>>> live.redraw() != png, live.size == LiveFigure.png_size(live.redraw())
(True, True)
>>> with Layer(ax) as layer:
...     _ = ax.plot([0, 1], [0, 1], [0, 1])
>>> len(layer), layer.remove(), len(layer)
(1, None, 0)
"""

from __future__ import annotations

import io
import struct

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

__all__ = ["LiveFigure", "Layer"]


class LiveFigure:
    """One figure, redrawn in place and shown by an image widget.

    Parameters
    ----------
    figsize : (width, height) in inches
    dpi : float
        Pixels per inch of the image (its size on screen at 100 % zoom).
    pad_inches : float
        Margin kept around the drawing when the crop is fixed.

    Attributes
    ----------
    fig : matplotlib.figure.Figure
        Not registered with pyplot: ``plt.show()`` and the inline backend
        never see it.
    png : bytes
        The last image drawn (empty before the first :meth:`redraw`).
    size : (width, height) in pixels of the last image
    """

    def __init__(self, figsize=(5.0, 4.0), dpi: float = 100.0, pad_inches: float = 0.05):
        self.fig = Figure(figsize=figsize, dpi=dpi)
        FigureCanvasAgg(self.fig)
        self.dpi = float(dpi)
        self.pad_inches = float(pad_inches)
        self._crop = None
        self._widget = None
        self.png = b""
        self.size = (0, 0)

    @property
    def widget(self):
        """The ``ipywidgets.Image`` showing the figure, made when first asked for
        (showing the last :meth:`redraw`, or a first one)."""
        if self._widget is None:
            import ipywidgets

            self._widget = ipywidgets.Image(value=self.png or self.redraw(), format="png")
        return self._widget

    def redraw(self) -> bytes:
        """Draw the figure as it is now; send it to the widget (if made); return the PNG.

        The crop is the tight bounding box of the first draw (plus
        ``pad_inches``), kept for every later draw: the image keeps its size
        and position while the artists move, and each redraw draws once.
        """
        if self._crop is None:
            renderer = self.fig.canvas.get_renderer()
            self._crop = self.fig.get_tightbbox(renderer).padded(self.pad_inches)
        buf = io.BytesIO()
        self.fig.savefig(buf, format="png", dpi=self.dpi, bbox_inches=self._crop)
        png = self.png = buf.getvalue()
        self.size = self.png_size(png)
        if self._widget is not None:
            self._widget.value = png
        return png

    def recrop(self) -> None:
        """Measure the crop again at the next :meth:`redraw` (after the layout changed)."""
        self._crop = None

    @staticmethod
    def png_size(png: bytes) -> tuple[int, int]:
        """(width, height) in pixels, read from the PNG header."""
        if png[:8] != b"\x89PNG\r\n\x1a\n":
            raise ValueError("Expected PNG bytes.")
        return struct.unpack(">II", png[16:24])


class Layer:
    """The artists that drawing calls add to an axes inside a ``with`` block,
    removable together (:meth:`remove`) to draw that part again.

    Parameters
    ----------
    ax : matplotlib axes (2D or 3D)
    """

    def __init__(self, ax):
        self.ax = ax
        self.artists: list = []
        self._before = None

    def __enter__(self):
        self._before = {id(a) for a in self.ax.get_children()}
        return self

    def __exit__(self, *exc):
        self.artists += [a for a in self.ax.get_children() if id(a) not in self._before]
        self._before = None
        return False

    def __len__(self) -> int:
        return len(self.artists)

    def remove(self) -> None:
        """Take every artist of the layer off the axes."""
        for artist in self.artists:
            artist.remove()
        self.artists = []
