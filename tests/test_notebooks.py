"""What nbval does not compare in the stored notebooks: figures and animations.

nbval skips image outputs, and tools/nbval_sanitize.cfg replaces animation
frames, so these tests check, for every chapter, that each captioned figure
cell really stores an image, that each animation cell stores an offline
player with all its frames, that nothing nbval compares holds image bytes
(pins are results, not pixels), and that the chapter follows the book's
conventions (exam-numbered captions, a static stand-in after every widget,
the exam's numbers asserted with assert_printed).
"""

import pathlib
import re

import pytest

from notebook_files import nbformat, sanitized

ROOT = pathlib.Path(__file__).resolve().parent.parent
BOOK = ROOT / "book"
CHAPTERS = sorted(BOOK.glob("exercise*.ipynb"))
CAPTION = re.compile(r"^Fig\. (\d|E\d\.\d+) — \S")
NOT_COMPARED = {"image/png", "image/jpeg", "application/vnd.jupyter.widget-view+json"}  # nbval skips these


def code_cells(path):
    return [c for c in nbformat.read(path, as_version=4).cells if c.cell_type == "code"]


def data_keys(cell):
    return {k for o in cell.get("outputs", []) for k in o.get("data", {})}


def test_there_are_chapters():
    assert CHAPTERS, "no book/exercise*.ipynb found"


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.name)
def test_every_captioned_figure_stores_an_image(path):
    figures = [c for c in code_cells(path) if "figure" in c.metadata.get("mystnb", {})]
    assert figures, f"{path.name}: no captioned figure"
    for cell in figures:
        caption = cell.metadata["mystnb"]["figure"].get("caption", "")
        assert CAPTION.match(caption), f"{path.name}: caption {caption[:40]!r} is not 'Fig. N — ...'"
        assert cell.metadata["mystnb"]["figure"].get("name"), f"{path.name}: figure {caption[:20]!r} has no name"
        assert "image/png" in data_keys(cell), f"{path.name}: figure {caption[:30]!r} stores no image"


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.name)
def test_every_animation_stores_an_offline_player(path):
    # to_html(anim) in the cell, or a robotics1.plotting.chapters function that calls it
    animations = [c for c in code_cells(path) if re.search(r"\bto_html\(|\w_animation\(", c.source)]
    assert animations, f"{path.name}: no animation"
    for cell in animations:
        html = "".join(o["data"].get("text/html", "") for o in cell.outputs if "data" in o)
        frames = html.count("data:image/png;base64,")
        assert frames >= 10, f"{path.name}: an animation stores {frames} frames"
        assert "https://" not in html and "http://" not in html, f"{path.name}: a player links the network"
        text = "".join(o["data"].get("text/plain", "") for o in cell.outputs if "data" in o)
        assert text.startswith(f"Animation: {frames} frames"), \
            f"{path.name}: the animation's text/plain {text[:40]!r} does not state its {frames} frames"


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.name)
def test_nothing_nbval_compares_holds_image_bytes(path):
    """Pins are results, not pixels: after the sanitizers, no compared output embeds an image."""
    for i, cell in enumerate(code_cells(path)):
        if "nbval-ignore-output" in cell.metadata.get("tags", []):
            continue
        for out in cell.get("outputs", []):
            for mime, value in out.get("data", {}).items():
                if mime in NOT_COMPARED:
                    continue
                assert not mime.startswith("image/"), f"{path.name}: code cell {i} stores {mime}, which nbval compares"
                images = re.findall(r"base64,(?!FRAME\b)|<svg\b", sanitized(value))
                assert not images, f"{path.name}: code cell {i} {mime} compares image bytes ({images[0]!r}...)"


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.name)
def test_every_widget_has_a_static_stand_in(path):
    cells = code_cells(path)
    widget_cells = [i for i, c in enumerate(cells) if re.search(r"widgets\.(interact|interactive)\b", c.source)]
    assert widget_cells, f"{path.name}: no widget to play with"
    for i in widget_cells:
        tags = set(cells[i].metadata.get("tags", []))
        assert {"remove-output", "nbval-ignore-output"} <= tags, f"{path.name}: widget cell {i} tags {tags}"
        later = [c for c in cells[i + 1:] if "figure" in c.metadata.get("mystnb", {})]
        assert later, f"{path.name}: no figure after the widget cell to stand in for it"


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.name)
def test_the_exams_numbers_are_asserted_in_the_notebook(path):
    source = "\n".join(c.source for c in code_cells(path))
    assert "assert_printed(" in source, f"{path.name}: the exam's numbers are not asserted"


MAX_CELL_LINES = 25


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.name)
def test_every_code_cell_reads_as_a_derivation(path):
    """At most 25 lines per code cell: figure and animation set-up lives in robotics1.plotting."""
    long = [(i, len(c.source.splitlines())) for i, c in enumerate(code_cells(path))
            if len(c.source.splitlines()) > MAX_CELL_LINES]
    assert not long, f"{path.name}: code cells (index, lines) longer than {MAX_CELL_LINES} lines: {long}"


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.name)
def test_formatting_comes_from_the_package(path):
    """No chapter defines its own result box or number formatting: robotics1.printing has them."""
    source = "\n".join(c.source for c in code_cells(path))
    own = re.findall(r"^def (result|tex_numbers|tup|compact|pose_columns|tex)\(", source, flags=re.M)
    assert not own, f"{path.name}: defines its own formatting helper(s) {own}; use robotics1.printing"


@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.name)
def test_no_result_typed_in_markdown(path):
    """A result box or summary with a decimal number is printed by code, never typed in Markdown."""
    cells = nbformat.read(path, as_version=4).cells
    for i, cell in enumerate(cells):
        if cell.cell_type != "markdown" or not re.search(r"\{admonition\}|^## Summary", cell.source, flags=re.M):
            continue
        numbers = re.findall(r"(?<![\w{])-?\d+\.\d+", cell.source)
        assert not numbers, f"{path.name}: markdown cell {i} types the number(s) {numbers} in a result or summary"
