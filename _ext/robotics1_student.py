"""Sphinx extension: each chapter and Practice page links its student notebook for download.

Listed in ``_config.yml`` (``sphinx.config.extensions``; ``local_extensions``
puts this folder on ``sys.path``). It does two things:

* **links**: on every chapter (``book/exerciseN``) and Practice set
  (``book/practice/seed-N``), a paragraph under the page's title links the
  page's student notebook (``student/<name>-student.ipynb`` of the built
  book, a relative link: the book works from disk);
* **writes** those notebooks into ``student/`` of the HTML output when the
  build has finished, with :func:`robotics1.student.write_all` (the same
  notebooks as ``./run student``, from the same sources: nothing is fetched).
"""

from __future__ import annotations

import pathlib
import re

from docutils import nodes
from sphinx.util.osutil import relative_uri

FOLDER = "student"
PAGE = re.compile(r"book/(exercise\d+|practice/seed-\d+)")


def _notebook(docname: str) -> str | None:
    m = PAGE.fullmatch(docname)
    if not m:
        return None
    from robotics1.student import notebook_name

    return notebook_name(m.group(1).split("/")[-1])


def link_notebook(app, doctree, docname):
    name = _notebook(docname)
    if name is None or app.builder.format != "html":
        return
    section = next(iter(doctree.findall(nodes.section)), None)
    if section is None:
        return
    href = relative_uri(app.builder.get_target_uri(docname), f"{FOLDER}/{name}")
    html = (f'<p class="r1-student-link"><a href="{href}" download="{name}">Download the student notebook '
            f'(<code>{name}</code>)</a>: each answer with a cell to fill in and a check that says '
            'right or wrong, for JupyterLab with the book\'s package installed.</p>')
    title = next(iter(section.findall(nodes.title)), None)
    section.insert(section.index(title) + 1 if title is not None else 0, nodes.raw("", html, format="html"))


def write_notebooks(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    from robotics1.student import write_all

    write_all(pathlib.Path(app.outdir) / FOLDER, pathlib.Path(app.srcdir) / "book")


def setup(app):
    app.connect("doctree-resolved", link_notebook)
    app.connect("build-finished", write_notebooks)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
