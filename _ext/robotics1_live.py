"""Sphinx extension: the chapters' "Play" widgets, live in the static book.

Listed in ``_config.yml`` (``sphinx.config.extensions``; ``local_extensions``
puts this folder on ``sys.path``). It does three things:

* **places** each live widget: in every chapter whose notebook has an
  ipywidgets ``interact`` cell, a ``<div class="r1-live">`` is inserted right
  after that cell (the cell's own position is the anchor: no marker in the
  notebook). The static stand-in figure that follows stays as it is, for the
  PDF and for readers without JavaScript;
* **generates** the widgets' numbers: ``robotics1.jsgen`` prints the package's
  sympy expressions as JavaScript into ``_static/play/generated/robotics1.js``
  of the built book (a build product, never committed);
* **loads** ``play/live.js`` and ``play/live.css`` (the book's small
  runtime: controls, SVG drawing, text results, kept in ``_ext/static/`` and
  added to ``html_static_path`` here) on those pages only. (Not in the
  book's ``_static/``: Jupyter Book links every script and stylesheet found
  there into every page.) The Practice page that draws a new set
  (``book/practice/new``) loads them too, with ``play/draw.js`` (the variants'
  draws) and ``play/practice.js`` (their answers, and the page).
"""

from __future__ import annotations

import pathlib
import re

from docutils import nodes

ROOT = pathlib.Path(__file__).resolve().parent.parent
GENERATED = "play/generated/robotics1.js"
GENERATED_PRACTICE = "play/generated/robotics1-practice.js"
WIDGET_CALL = "widgets.interact("


def _jsgen():
    from robotics1 import jsgen
    return jsgen


def _widget_name(docname: str) -> str | None:
    m = re.fullmatch(r"(?:.*/)?exercise(\d+)", docname)
    return f"ex{m.group(1)}" if m else None


def _is_widget_cell(node) -> bool:
    return (isinstance(node, nodes.container) and node.get("nb_element") == "cell_code"
            and WIDGET_CALL in node.astext())


def place_widgets(app, doctree, docname):
    name = _widget_name(docname)
    if name is None:
        return
    cells = [n for n in doctree.findall(_is_widget_cell)]
    if not cells:
        return
    cell = cells[0]
    html = (f'<div class="r1-live" data-widget="{name}" role="group" '
            f'aria-label="Live widget: the sliders above, computed in your browser">'
            '<p class="r1-live-note">The widget needs JavaScript; the figure below shows what it does.</p>'
            '</div>')
    cell.parent.insert(cell.parent.index(cell) + 1, nodes.raw("", html, format="html"))
    app.env.r1_live_pages = getattr(app.env, "r1_live_pages", set()) | {docname}


#: the Practice page that draws a new set in the browser (robotics1.variants.new_set_page)
NEW_SET_PAGE = "book/practice/new"


def add_assets(app, pagename, templatename, context, doctree):
    new_set = pagename == NEW_SET_PAGE
    if not (new_set or pagename in getattr(app.env, "r1_live_pages", set())):
        return
    app.add_js_file(GENERATED, priority=600)
    app.add_js_file("play/live.js", priority=601)
    app.add_css_file("play/live.css")
    if new_set:   # besides the widgets' runtime (its inverses, scenes): the draws, the page
        app.add_js_file(GENERATED_PRACTICE, priority=600)
        app.add_js_file("play/draw.js", priority=602)
        app.add_js_file("play/practice.js", priority=603)


def write_generated(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    for name, practice in ((GENERATED, False), (GENERATED_PRACTICE, True)):
        out = pathlib.Path(app.outdir) / "_static" / name
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(_jsgen().generate_cached(cache=ROOT / "_build" / ".cache" / "jsgen", practice=practice),
                       encoding="utf-8")


def add_static_path(app, config):
    config.html_static_path.append(str(pathlib.Path(__file__).resolve().parent / "static"))


def setup(app):
    app.connect("config-inited", add_static_path)
    app.connect("doctree-resolved", place_widgets)
    app.connect("html-page-context", add_assets)
    app.connect("build-finished", write_generated)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": False}
