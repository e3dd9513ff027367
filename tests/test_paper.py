"""The exam paper and its answer key as HTML (robotics1.paper), without a browser: the paper
holds the header, the statements with their data and no answer; the key holds every answer of
``robotics1 solve`` and the class of each inverse problem; a missing Chromium, playwright or
MathJax is named before any work. The printed PDFs are tested in tests/browser/test_paper_pdf.py."""

from __future__ import annotations

import html.parser
import re
import sys

import pytest

from robotics1 import exam, paper
from robotics1 import variants as variant

# The figures' file names by role, as variants.figures writes them (nothing is drawn here).
FIGS = {"ex1": "ex1-frames.png", "ex2-rest": "ex2-rest.png", "ex2-end": "ex2-end.png", "ex3": "ex3-workspace.png",
        "ex4": "ex4-gears.png", "ex5": "ex5-targets.png"}
SEED = 7
KINDS = ("regular", "singular", "singular-single", "singular-infinite", "none")


class _Text(html.parser.HTMLParser):
    """The text of a page and its images' sources (what a reader sees, less the scripts)."""

    def __init__(self):
        super().__init__()
        self.parts, self.images, self._skip = [], [], 0

    def handle_starttag(self, tag, attrs):
        if tag in ("script", "style", "title"):
            self._skip += 1
        if tag == "img":
            self.images.append(dict(attrs)["src"])

    def handle_endtag(self, tag):
        if tag in ("script", "style", "title"):
            self._skip -= 1

    def handle_data(self, data):
        if not self._skip:
            self.parts.append(data)


def _read(page: str) -> tuple[str, list[str]]:
    parser = _Text()
    parser.feed(page)
    return "".join(parser.parts), parser.images


@pytest.fixture(scope="module", params=["exam", f"seed-{SEED}"])
def made(request):
    """(variant, solutions, exercises, paper's HTML, key's HTML) of the exam and of one seed."""
    v = paper.exam_variant() if request.param == "exam" else variant.draw(SEED)
    solutions = variant.solve_all(v)
    checks = variant.check_all(v, solutions)
    exercises = variant.build(v, solutions, checks, FIGS)
    return (v, solutions, exercises, paper.paper_html(v, exercises, mathjax="mathjax/tex-chtml.js"),
            paper.key_html(v, exercises, solutions, mathjax="mathjax/tex-chtml.js"))


def test_exam_variant_is_the_data_file():
    v = paper.exam_variant()
    for ex in ("ex1", "ex2", "ex3", "ex4"):
        assert v["data"][ex] == exam.spec_of(ex).exam_data()
    targets = exam.exam_targets()
    assert len(v["data"]["ex5"]["targets"]) == len(targets) == 4
    for t, name in zip(v["data"]["ex5"]["targets"], targets):
        assert {**t, "L": v["data"]["ex5"]["L"]} == exam.exam_data("ex5", name)
    answers = variant.answers_of(variant.solve_all(v))
    assert (answers["ex4"]["N"], answers["ex4"]["N_e"]) == (144000, 36000)          # the official solution's
    assert [a["kind"] for a in answers["ex5"]] == ["regular", "singular-infinite", "none", "singular-single"]


def test_paper_has_the_header_and_every_statement(made):
    v, _, exercises, page, _ = made
    text, images = _read(page)
    assert "Robotics 1" in text and "180 minutes" in text and "Open books" in text
    if v["seed"] is None:
        assert '<td class="label">Date:</td><td class="value">22 November 2024</td>' in page
    else:
        assert re.search(r'<td class="label">Date:</td><td class="blank"></td>', page)   # a line to fill in
        assert f"seed {SEED}" in text
    for e in exercises:
        assert f"Exercise {e.number} — {e.title}" in text
        statement, _ = _read(paper.markdown_html(e.statement))
        assert statement in text
    assert images == [f"figures/{f}" for e in exercises for role, f, _ in e.figures if role == "statement"]
    assert '<script src="mathjax/tex-chtml.js"></script>' in page


def test_a_leaked_answer_is_found(made):
    """The no-leak check can fail: an answer's number written into the paper is found, a
    one-digit integer is not."""
    v, solutions, _, page, _ = made
    text, _ = _read(page)
    answer = sorted(n for n in paper.answer_numbers(solutions) - paper.data_numbers(v) if "." in n)[0]
    assert paper.leaked_numbers(text + f" the answer {answer}", solutions, v) == {answer}
    assert not paper.leaked_numbers(text + " Fig. 2", solutions, v)


def test_paper_holds_no_answer(made):
    """No answer's number at the decimals printed (but a datum's own, e.g. n = r_l / r_m = 20 with
    r_l = 20), no class of an inverse problem, no solution figure, no answer box."""
    v, solutions, _, page, _ = made
    text, _ = _read(page)
    assert len(paper.answer_numbers(solutions)) > 40
    leaked = paper.leaked_numbers(text, solutions, v)
    assert not leaked, leaked
    words = set(re.findall(r"[a-z-]+", text))
    assert not words & {"regular", "singular-single", "singular-infinite"}
    assert "ATAN2" not in text and "check-answer" not in page and "answer-key" not in page


def test_paper_date_option():
    v = variant.draw(SEED)
    solutions = variant.solve_all(v)
    page = paper.paper_html(v, variant.build(v, solutions, variant.check_all(v, solutions), FIGS),
                            date="3 March 2027")
    assert '<td class="label">Date:</td><td class="value">3 March 2027</td>' in page
    assert "<script" not in page          # no MathJax named: no script (a page to read, not to print)


def test_key_holds_every_answer_and_class(made):
    v, solutions, exercises, _, key = made
    text, images = _read(key)
    printed = paper.printed_answers(solutions)
    for ex, texts in printed.items():
        for t in texts if isinstance(texts, list) else [texts]:
            assert t in text, (ex, t)               # verbatim, as robotics1 solve prints it
    answers = variant.answers_of(solutions)
    classes = text[text.index("Exercise 1"):text.index("Exercise 2")]
    assert f"the YXY angles: {answers['ex1']['kind']}" in classes
    ex5 = text[text.index("Exercise 5"):]
    for a in answers["ex5"]:
        assert a["kind"] in ex5
    assert set(paper.numbers_in(text)) >= paper.answer_numbers(solutions)
    for e in exercises:
        assert "Key steps" in text and _read(paper.markdown_html(e.solution))[0] in text
        # each check, its symbols as math (as on the Practice pages)
        assert all(_read(paper.markdown_html(variant.check_markdown(c)))[0].replace("\\*", "*") in text
                   for c in e.checks)
    assert images == [f"figures/{f}" for e in exercises for role, f, _ in e.figures if role == "solution"]


def test_markdown_html():
    md = "A $x < y$ and `code`.\n\n| a | $b$ |\n|---|---|\n| 1 | **2** |\n\n- one\n- two"
    assert paper.markdown_html(md) == (
        "<p>A $x &lt; y$ and <code>code</code>.</p>\n"
        "<table><thead><tr><th>a</th><th>$b$</th></tr></thead><tbody><tr><td>1</td><td><strong>2</strong></td>"
        "</tr></tbody></table>\n<ul><li>one</li><li>two</li></ul>")


def test_numbers_in():
    assert paper.numbers_in("P1 = (−1.5000, 2), q3 = 1e-09, 7.1e-4 2024") == ["-1.5000", "2", "1e-09", "7.1e-4",
                                                                              "2024"]


def test_missing_tools_are_named(monkeypatch):
    monkeypatch.setenv("ROBOTICS1_CHROMIUM", "/nowhere/chromium")
    monkeypatch.setenv("ROBOTICS1_MATHJAX", "/nowhere/mathjax")
    monkeypatch.setitem(sys.modules, "playwright.sync_api", None)      # import fails
    with pytest.raises(paper.PaperError) as err:
        paper.require()
    message = str(err.value)
    assert "playwright" in message and "ROBOTICS1_CHROMIUM=/nowhere/chromium" in message
    assert "MathJax" in message and "npm ci" in message


def test_variant_pdf_without_tools_writes_nothing(monkeypatch, tmp_path, capsys):
    monkeypatch.setenv("ROBOTICS1_MATHJAX", str(tmp_path / "none"))
    out = tmp_path / "v"
    assert variant.main(["--seed", "7", "--pdf", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("./run variant --seed 7 --pdf: cannot print the PDFs without MathJax 3")
    assert not out.exists()


@pytest.mark.parametrize("argv", [["--exam", "--seed", "1"], ["--seed", "1", "--date", "1 May"],
                                  ["--exam", "--pdf", "--date", "1 May"], []])
def test_variant_arguments_refused(argv):
    with pytest.raises(SystemExit) as err:
        variant.main(argv)
    assert err.value.code == 2
