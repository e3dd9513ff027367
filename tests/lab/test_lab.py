"""The chapters in JupyterLab, as its users run them (see conftest.py).

Each chapter is opened in the project's JupyterLab and run to the end
(``notebook:run-all-cells``); then what the page shows is checked: no error,
every figure loaded, the Markdown rendered as the book renders it
(jupyterlab-myst: no raw directive fence or role, the math typeset), and each
widget's sliders shown, one of them moved ten times with the keyboard, each
move redrawing the widget's output. The redraw times are reported (terminal
summary, ``tools/bench_lab.py``), never asserted.
"""

from __future__ import annotations

import re

import pytest

import lab
from conftest import REDRAWS

# What a Markdown source shows when it is not rendered: a directive fence
# (```{exercise}, :::{note}), a role ({ref}`...`), TeX delimiters.
RAW_MYST = re.compile(r"(```|:::)\s*\{[\w-]+\}|\{[\w:-]+\}`")
MOVES = 10


def test_the_page_reached_nothing_but_this_jupyterlab(page, runs):
    assert page.blocked == [], f"requests outside JupyterLab: {page.blocked[:5]}"


def test_the_page_raised_no_error(page, runs):
    assert page.page_errors == [], f"uncaught errors in the page: {page.page_errors[:5]}"


def test_runs_to_the_end_without_errors(chapter, runs, reports):
    report = reports(chapter)
    assert report["errors"] == [], f"{chapter}: error outputs {report['errors']}"
    assert runs[chapter]["ok"], f"{chapter}: run-all did not run every cell"
    assert report["stderr"] == [], f"{chapter}: stderr outputs {report['stderr'][:3]}"
    assert report["kernel"] == "idle", f"{chapter}: kernel still {report['kernel']}"


def test_every_figure_shows(chapter, reports):
    report = reports(chapter)
    assert report["pngOutputs"], f"{chapter}: no figure output at all"
    cells_with_images = {img["cell"] for img in report["images"] if img["loaded"]}
    missing = sorted(set(report["pngOutputs"]) - cells_with_images)
    assert not missing, f"{chapter}: figure outputs of cells {missing} show no loaded image"
    broken = [img for img in report["images"] if not (img["loaded"] and img["shown"] > 0)]
    assert not broken, f"{chapter}: images not loaded or not shown: {broken[:3]}"


def test_markdown_reads_as_in_the_book(chapter, reports):
    report = reports(chapter)
    cells = report["markdown"]
    assert cells, f"{chapter}: no Markdown"
    unrendered = [c["cell"] for c in cells if not c["rendered"]]
    assert not unrendered, f"{chapter}: Markdown cells {unrendered} not rendered"
    raw = [(c["cell"], m.group(0)) for c in cells for m in [RAW_MYST.search(c["text"])] if m]
    assert not raw, f"{chapter}: raw MyST shows in cells {raw[:5]}"
    untypeset = [c["cell"] for c in cells if c["math"] and (c["typeset"] == 0 or "$" in c["text"])]
    assert not untypeset, f"{chapter}: math not typeset in Markdown cells {untypeset}"
    latex = [o["cell"] for o in report["latex"] if o["typeset"] == 0]
    assert not latex, f"{chapter}: LaTeX outputs of cells {latex} not typeset"


def test_widgets_show_their_sliders_and_redraw(chapter, page, reports):
    report = reports(chapter)
    assert report["widgets"], f"{chapter}: no widget in the output"
    for widget in report["widgets"]:
        assert widget["sliders"] > 0, f"{chapter}: widget of cell {widget['cell']} has no slider"
        assert widget["shown"] == widget["sliders"], f"{chapter}: sliders not all shown: {widget}"
        moves = lab.measure_widget(page, chapter, widget["cell"], MOVES)
        stale = [k for k, m in enumerate(moves) if not m["redrawn"]]
        assert not stale, f"{chapter}: slider moves {stale} did not redraw the output: {moves[stale[0]]}"
        values = {m["value"] for m in moves}
        assert len(values) == 2, f"{chapter}: the slider did not move back and forth: {values}"
        REDRAWS[chapter.removesuffix(".ipynb")] = [m["ms"] for m in moves]
    # the moves raised nothing in the widget's output
    after = page.evaluate(lab.REPORT_JS, {"path": chapter, "timeoutMs": lab.TIMEOUT_MS})
    assert after["errors"] == [] and after["stderr"] == [], f"{chapter}: {after['errors']} {after['stderr'][:2]}"
