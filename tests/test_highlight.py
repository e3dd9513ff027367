"""The book's highlighted code without its plain spans (``_ext/robotics1_highlight.py``) is drawn
exactly as pygments' own: every character with the same declarations, in the light and dark theme."""

from __future__ import annotations

import configparser
import functools
import inspect
import pathlib
from html.parser import HTMLParser

import pytest
from pygments import highlight
from pygments.formatters import HtmlFormatter
from pygments.lexers import PythonConsoleLexer, PythonLexer

from _ext import robotics1_highlight as hl
from robotics1 import rotations


@functools.cache
def theme_stylesheet() -> str:
    """pygments.css as the theme writes it, from the style names of its theme.conf (imported
    here: Sphinx's theme takes 2 s to import, which every xdist worker would pay at collection)."""
    import pydata_sphinx_theme
    from pydata_sphinx_theme.pygments import get_pygments_stylesheet

    conf = configparser.ConfigParser()
    conf.read(pathlib.Path(pydata_sphinx_theme.__file__).parent / "theme" / "pydata_sphinx_theme" / "theme.conf")
    return get_pygments_stylesheet(conf["options"]["pygments_light_style"], conf["options"]["pygments_dark_style"])


# as if sphinx-copybutton were told to leave the prompts out of what it copies
KEEP = hl.named_classes(".linenos, .gp")
# code as the chapters show it: the first part of a module of the package (names, numbers,
# strings, f-strings, comments, operators, docstrings)
SAMPLE = inspect.getsource(rotations)[:12_000]


class Drawn(HTMLParser):
    """Each character of a highlighted block with the classes of the spans around it."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack: list[list[str]] = []
        self.chars: list[tuple[str, tuple[str, ...]]] = []
        self.spans = 0

    def handle_starttag(self, tag, attrs):
        if tag == "span":
            self.spans += 1
            self.stack.append((dict(attrs).get("class") or "").split())

    def handle_endtag(self, tag):
        if tag == "span":
            self.stack.pop()

    def handle_data(self, data):
        classes = tuple(c for level in self.stack for c in level)
        self.chars += [(ch, classes) for ch in data]


def drawn(html: str) -> Drawn:
    parser = Drawn()
    parser.feed(html)
    return parser


def looks(chars, theme: str) -> list[tuple[str, frozenset[str]]]:
    """Each character with the declarations it is drawn with: the block's, then its classes' over them."""
    found = hl.rules(theme_stylesheet())
    base = found[theme].get(None, frozenset())
    out = []
    for ch, classes in chars:
        decl = {d.split(":", 1)[0]: d for d in base}
        for cls in classes:
            decl.update({d.split(":", 1)[0]: d for d in found[theme].get(cls, frozenset())})
        out.append((ch, frozenset(decl.values())))
    return out


@functools.cache
def render(formatter_class) -> Drawn:
    return drawn(highlight(SAMPLE, PythonLexer(), formatter_class(style="default")))


def test_the_plain_classes_are_read_from_the_themes_stylesheet():
    plain = hl.plain_classes(theme_stylesheet(), KEEP)
    assert {"n", "p", "w"} <= plain, plain
    # drawn otherwise than the block in one theme at least: never plain
    assert not {"k", "o", "mi", "s2", "c1"} & plain, plain
    # drawn as the block, but named in copybutton_exclude: kept
    assert "gp" in hl.plain_classes(theme_stylesheet()) and "gp" not in plain
    doctest = highlight(">>> x = 1\n>>> x\n1\n", PythonConsoleLexer(), hl.formatter_without(plain)())
    assert doctest.count('<span class="gp">&gt;&gt;&gt; </span>') == 2, doctest


def test_code_is_drawn_as_before_with_fewer_spans():
    before, after = render(HtmlFormatter), render(hl.formatter_without(hl.plain_classes(theme_stylesheet(), KEEP)))
    assert "".join(c for c, _ in after.chars) == "".join(c for c, _ in before.chars)
    assert "".join(c for c, _ in before.chars).strip() == SAMPLE.strip()
    for theme in hl.THEMES:
        assert looks(after.chars, theme) == looks(before.chars, theme), theme
    assert after.spans < 0.7 * before.spans, (after.spans, before.spans)


@pytest.mark.parametrize("extra", ["o", "k", "mi"])
def test_a_class_that_is_not_plain_would_change_the_drawing(extra):
    """The comparison above can fail: unwrapping one styled class more changes some characters."""
    plain = hl.plain_classes(theme_stylesheet(), KEEP) | {extra}
    before, after = render(HtmlFormatter), render(hl.formatter_without(plain))
    assert any(looks(after.chars, theme) != looks(before.chars, theme) for theme in hl.THEMES)


def test_rules_read_each_theme_and_the_block():
    css = ('html[data-theme="light"] .highlight { background: #fff; color: #111 }\n'
           'html[data-theme="light"] .highlight .n { color: #111 } /* Name */\n'
           'html[data-theme="light"] .highlight .k { color: #111; font-weight: bold }\n'
           'html[data-theme="dark"] .highlight { background: #000; color: #eee }\n'
           'html[data-theme="dark"] .highlight .n { color: #abc }\n')
    found = hl.rules(css)
    assert found["light"][None] == {"background:#fff", "color:#111"}
    assert found["light"]["k"] == {"color:#111", "font-weight:bold"}
    plain = hl.plain_classes(css)
    assert "k" not in plain          # bold in the light theme
    assert "n" not in plain          # another colour in the dark one
    assert "p" in plain              # no rule in either
    assert "p" not in hl.plain_classes(css, hl.named_classes(".linenos, .p"))   # looked for elsewhere
