"""Sphinx extension: highlighted code without the spans that change nothing.

Listed in ``_config.yml`` (``sphinx.config.extensions``; ``local_extensions``
puts this folder on ``sys.path``).

Pygments wraps every token in ``<span class="...">``, also the tokens whose
style is the code block's own: with the theme's styles (pydata-sphinx-theme's
``pygments_light_style`` and ``pygments_dark_style``, a11y-high-contrast
light and dark) a name (``.n``), a punctuation mark (``.p``) and white space
(``.w``) are drawn in the ``.highlight`` block's colour and nothing else, in
both themes. They are half of a chapter's code spans (Exercise 1: 2,253 of
4,281), and every element costs the page's load, its layout and each
accessibility check. This extension has Sphinx's highlighter leave those
tokens unwrapped (pygments then also joins neighbouring ones into one text),
so the code looks exactly as before with half the elements.

Which classes are plain is read from the very stylesheet the theme writes
(``pydata_sphinx_theme.pygments.get_pygments_stylesheet``, with the theme's
style names): a class is plain when, in the light and in the dark theme
alike, its rule is absent or sets only the block's own colour; a class that
something else looks for stays (the classes of sphinx-copybutton's
``copybutton_exclude``, which it leaves out of what it copies: were the
prompts ``.gp`` listed there, they would keep their spans). Nothing is listed
by hand; ``tests/test_highlight.py`` checks that every character of
a code sample is drawn with the same declarations as without this extension.
"""

from __future__ import annotations

import re

from pygments.formatters import HtmlFormatter
from pygments.token import STANDARD_TYPES
from sphinx.errors import ExtensionError

THEMES = ("light", "dark")
RULE = re.compile(r'^html\[data-theme="(\w+)"\] \.highlight(?: \.([\w-]+))? \{ ([^}]*) \}', re.MULTILINE)


def declarations(text: str) -> frozenset[str]:
    """``"color: #080808; font-weight: bold"`` -> {"color:#080808", "font-weight:bold"} (case kept)."""
    return frozenset(re.sub(r"\s+", "", d) for d in text.split(";") if d.strip())


def rules(stylesheet: str) -> dict[str, dict[str | None, frozenset[str]]]:
    """{theme: {class or None (the block itself): its declarations}} of the theme's pygments.css."""
    out: dict[str, dict[str | None, frozenset[str]]] = {t: {} for t in THEMES}
    for theme, cls, body in RULE.findall(stylesheet):
        if theme in out:
            out[theme].setdefault(cls or None, frozenset())
            out[theme][cls or None] |= declarations(body)
    return out


def named_classes(selectors: str) -> frozenset[str]:
    """The classes a CSS selector list names: ``".linenos, .gp"`` -> {"linenos", "gp"}."""
    return frozenset(re.findall(r"\.([\w-]+)", selectors or ""))


def plain_classes(stylesheet: str, keep: frozenset[str] = frozenset()) -> frozenset[str]:
    """The token classes of ``STANDARD_TYPES`` drawn as the block itself in every theme: no rule of
    their own, or one that sets only the colour the block already has; but those in ``keep``
    (classes something else looks for, e.g. in sphinx-copybutton's ``copybutton_exclude``)."""
    found = rules(stylesheet)
    plain = set()
    for cls in STANDARD_TYPES.values():
        if not cls or cls in keep:
            continue
        ok = True
        for theme in THEMES:
            base = {d for d in found[theme].get(None, frozenset()) if d.startswith("color:")}
            own = found[theme].get(cls, frozenset())
            ok &= own <= base
        if ok:
            plain.add(cls)
    return frozenset(plain)


def theme_stylesheet(app) -> str:
    """The pygments.css that pydata-sphinx-theme will write, from the same style names."""
    try:
        from pydata_sphinx_theme.pygments import get_pygments_stylesheet
    except ImportError as err:   # pragma: no cover - the pinned theme has it
        raise ExtensionError(f"Expected pydata_sphinx_theme.pygments.get_pygments_stylesheet, got {err}.")
    options = dict(app.builder.theme.get_options()) if hasattr(app.builder, "theme") else {}
    options.update(getattr(app.builder, "theme_options", None) or app.config.html_theme_options or {})
    names = [options.get(f"pygments_{t}_style") for t in THEMES]
    if not all(names):
        raise ExtensionError(f"Expected the theme's pygments_light_style and pygments_dark_style, got {names}.")
    return get_pygments_stylesheet(*names)


def formatter_without(plain: frozenset[str]) -> type[HtmlFormatter]:
    """An HtmlFormatter that leaves the tokens of the ``plain`` classes unwrapped."""

    class PlainFormatter(HtmlFormatter):
        def _get_css_classes(self, ttype):
            classes = super()._get_css_classes(ttype)
            return "" if set(classes.split()) <= plain else classes

    return PlainFormatter


def builder_inited(app) -> None:
    highlighter = getattr(app.builder, "highlighter", None)
    if app.builder.format != "html" or highlighter is None:
        return
    # sphinx-copybutton finds what it must not copy by these selectors (its default: ".linenos")
    keep = named_classes(getattr(app.config, "copybutton_exclude", ""))
    plain = plain_classes(theme_stylesheet(app), keep)
    if not plain:
        return
    base = highlighter.formatter
    if not issubclass(base, HtmlFormatter):   # pragma: no cover - Sphinx's PygmentsBridge
        raise ExtensionError(f"Expected Sphinx's HTML highlighter to use an HtmlFormatter, got {base}.")
    highlighter.formatter = formatter_without(plain)


def setup(app):
    # after the builder made its highlighter (StandaloneHTMLBuilder.init_highlighter)
    app.connect("builder-inited", builder_inited)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
