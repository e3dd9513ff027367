"""Sphinx extension: accessible names of the folded code cells (WCAG 2.5.3, label in name).

Listed in ``_config.yml`` (``sphinx.config.extensions``, after ``myst_nb``;
``local_extensions`` puts this folder on ``sys.path``).

myst-nb writes each folded cell (tag ``hide-input``, ``hide-cell``, ...) as

    <details class="admonition hide ..."><summary aria-label="Toggle hidden content">
      <p class="collapsed admonition-title">Show code cell source</p>
      <p class="expanded admonition-title">Hide code cell source</p></summary>

(``myst_nb.sphinx_.visit_HideCellInput``): the summary's accessible name is
"Toggle hidden content", which does not contain the text a reader sees on it,
so a speech-input user who says "click Show code cell source" reaches nothing
(axe-core's ``label-content-name-mismatch``, serious; an experimental rule,
not run, in 4.11). This extension writes the same HTML without the
``aria-label``: the summary is then named by its own visible text (myst-nb's
CSS shows one of the two paragraphs, ``display: none`` on the other), "Show
code cell source" when folded and "Hide code cell source" when open; the
details element tells its state itself.
"""

from __future__ import annotations

from html import escape

from myst_nb.sphinx_ import HideCodeCellNode, depart_HideCellInput


def visit_hide_cell(self, node: HideCodeCellNode) -> None:
    """myst-nb's ``visit_HideCellInput`` (myst-nb 1.x), without the summary's ``aria-label``."""
    classes = " ".join(node["classes"])
    self.body.append(f'<details class="admonition hide {classes}">\n')
    self.body.append("<summary>\n")
    self.body.append(f'<p class="collapsed admonition-title">{escape(node["prompt_show"])}</p>\n')
    self.body.append(f'<p class="expanded admonition-title">{escape(node["prompt_hide"])}</p>\n')
    self.body.append("</summary>\n")


def setup(app):
    app.setup_extension("myst_nb")   # its node handlers first, then ours over them
    app.add_node(HideCodeCellNode, override=True, html=(visit_hide_cell, depart_HideCellInput))
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
