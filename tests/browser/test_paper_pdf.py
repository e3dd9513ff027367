"""The exam paper and its answer key printed (robotics1.paper; ``./run variant --exam --pdf``,
``./run variant --seed N --pdf``), by the session's Chromium, offline. Each PDF is printed ONCE
per session (``printed``): the exam's by the command itself (``python -m robotics1 variant
--exam --pdf``, in a process of its own with its own Chromium), one seed's by
:func:`robotics1.paper.write_paper` with the session's browser. Every check reads those files with pypdf: A4 pages; the paper's text holds
the data and none of the answers' numbers (at the decimals printed; a number that is also a
datum, such as n = 20 with r_l = 20, is the datum's); the key's text holds every one, and each
class; every image lies inside its page (and its margins); no heading is the last line of its page.
"""

from __future__ import annotations

import re
import subprocess
import sys

import pytest
from pypdf import PdfReader

from robotics1 import paper
from robotics1 import variants as variant

SEED = 7
A4_PT = (595.28, 841.89)
MARGIN_PT = 16 / 25.4 * 72          # paper.MARGIN: 16 mm on every side but the foot's 18 mm
VARIANTS = ("exam", f"seed-{SEED}")


@pytest.fixture(scope="module")
def printed(browser, tmp_path_factory):
    """name -> (variant, solutions, folder with exam.pdf and answers.pdf)."""
    made = {}
    out = tmp_path_factory.mktemp("paper")
    r = subprocess.run([sys.executable, "-m", "robotics1", "variant", "--exam", "--pdf", "--out", str(out / "exam")],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "the exam: 14 independent checks passed" in r.stdout and "exam.pdf (2 pages)" in r.stdout, r.stdout
    assert (out / "exam" / "statement.md").read_text().startswith("# The exam of 22 November 2024\n")
    v = paper.exam_variant()
    made["exam"] = (v, variant.solve_all(v), out / "exam")
    v, solutions, checks = variant.make(SEED)
    paper.write_paper(v, solutions, checks, out / f"seed-{SEED}", browser=browser)
    made[f"seed-{SEED}"] = (v, solutions, out / f"seed-{SEED}")
    return made


_TEXTS: dict = {}


def _pages(pdf) -> list[str]:
    """Each page's text (read once per file)."""
    if pdf not in _TEXTS:
        _TEXTS[pdf] = [page.extract_text() for page in PdfReader(pdf).pages]
    return _TEXTS[pdf]


@pytest.mark.parametrize("name", VARIANTS)
@pytest.mark.parametrize("which", ["exam.pdf", "answers.pdf"])
def test_pages_are_a4(printed, name, which):
    pages = PdfReader(printed[name][2] / which).pages
    assert len(pages) >= 2
    for page in pages:
        box = page.mediabox
        assert abs(float(box.width) - A4_PT[0]) < 1 and abs(float(box.height) - A4_PT[1]) < 1, box


@pytest.mark.parametrize("name", VARIANTS)
def test_paper_holds_data_and_no_answer(printed, name):
    v, solutions, folder = printed[name]
    text = "\n".join(_pages(folder / "exam.pdf"))
    found = set(paper.numbers_in(text))
    # the data as typed, where they are plain decimals: what shows that the formulas' text is read
    plain = {part.strip() for table in [*v["data"].values(), *v["data"]["ex5"]["targets"]]
             for value in table.values() if isinstance(value, str) for part in value.split(",")
             if re.fullmatch(r"-?\d+(\.\d+)?", part.strip())}
    assert plain and plain <= found, plain - found
    leaked = paper.leaked_numbers(text, solutions, v)
    assert not leaked, leaked
    assert "Robotics 1" in text and "180 minutes" in text and "Open books" in text
    assert ("22 November 2024" in text) == (name == "exam")
    assert not set(re.findall(r"[a-z-]+", text)) & {"regular", "singular-single", "singular-infinite"}


@pytest.mark.parametrize("name", VARIANTS)
def test_key_holds_every_answer(printed, name):
    v, solutions, folder = printed[name]
    text = "\n".join(_pages(folder / "answers.pdf"))
    missing = paper.answer_numbers(solutions) - set(paper.numbers_in(text))
    assert not missing, missing
    answers = variant.answers_of(solutions)
    for kind in [answers["ex1"]["kind"], *(a["kind"] for a in answers["ex5"])]:
        assert f"kind = {kind}" in text
    assert text.count("Class of the inverse problem") == 2


def _images(page):
    """Each image drawn on the page: (name, (x0, y0, x1, y1)) in points, from the transformation
    matrix in force at its Do (an image fills the unit square of its matrix)."""
    drawn = []

    def visit(op, args, cm, tm):
        if op == b"Do":
            xobject = page["/Resources"]["/XObject"][args[0]].get_object()
            if xobject.get("/Subtype") == "/Image":
                a, b, c, d, e, f = (float(x) for x in cm)
                xs, ys = [e, a + e, c + e, a + c + e], [f, b + f, d + f, b + d + f]
                drawn.append((str(args[0]), (min(xs), min(ys), max(xs), max(ys))))

    page.extract_text(visitor_operand_before=visit)
    return drawn


@pytest.mark.parametrize("name", VARIANTS)
@pytest.mark.parametrize("which", ["exam.pdf", "answers.pdf"])
def test_every_figure_fits_the_page(printed, name, which):
    pages = PdfReader(printed[name][2] / which).pages
    count = 0
    for k, page in enumerate(pages, start=1):
        drawn = _images(page)
        assert len(drawn) == len(page.images), f"page {k}: an image drawn where this test does not look"
        box = page.mediabox
        for image, (x0, y0, x1, y1) in drawn:
            inside = (x0 >= MARGIN_PT - 1 and y0 >= MARGIN_PT - 1 and x1 <= float(box.width) - MARGIN_PT + 1
                      and y1 <= float(box.height) - MARGIN_PT + 1)
            assert inside, f"page {k}: {image} at {(x0, y0, x1, y1)} outside the margins of {box}"
        count += len(drawn)
    # the paper: the statement figures (Exercises 2 and 4); the key: the solution figures (1, 2, 3, 5)
    assert count == (2 if which == "exam.pdf" else 4)


@pytest.mark.parametrize("name", VARIANTS)
@pytest.mark.parametrize("which", ["exam.pdf", "answers.pdf"])
def test_no_heading_at_a_page_foot(printed, name, which):
    headings = re.compile(r"^(Exercise \d — .*|Class of the inverse problem|Answers \(robotics1 solve\)|Key steps|"
                          r"Checked independently)$")
    for k, text in enumerate(_pages(printed[name][2] / which), start=1):
        lines = [line.strip() for line in text.splitlines() if line.strip()]
        body = [line for line in lines if not re.search(r"— \d+ / \d+$", line)]     # less the page number
        assert not headings.match(body[-1]), f"page {k} ends with the heading {body[-1]!r}"
