"""`./run pdf`: the solved exam printed by Chromium (tools/pdf.py) from the
built book, offline; its text (read with pypdf) holds every answer of the
official solution, each in its own chapter, with the solutions open."""

from __future__ import annotations

import importlib.util
import pathlib
import re

import pytest
from pypdf import PdfReader

from book_pages import ROOT

_spec = importlib.util.spec_from_file_location("pdf_tool", ROOT / "tools" / "pdf.py")
pdf_tool = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(pdf_tool)

# Every number and result the official solution prints (the exam's folder,
# /work/shared/exam), as the chapters print them; minus signs as "-".
ANSWERS = {
    1: ["0.5000", "-0.7071", "0.7071", "0.8660", "-0.3536", "0.3536", "0.9330", "-0.0670", "0.8598", "0.4495",
        "0.2424", "-0.3624", "0.2026", "0.9097", "0.3598", "-0.8700", "0.3371", "0.9793", "-2.7625", "1.3668",
        "2.6647", "0.3791", "-1.3668", "-0.4769"],
    2: ["0.5632", "0.6579", "0.5000", "-1.1740", "-0.3251", "-0.3798", "0.8660", "0.9665", "0.7597", "-0.6503",
        "0.1000"],
    3: ["q2-Lsinq3", "q1+Lcosq3"],
    4: ["80", "0.25", "20", "0.284", "352", "144000", "36000", "-0.056", "-0.349"],
    5: ["1.9718", "5.0607", "2.6220", "-0.7854", "-0.4010", "-2.6220", "1.5708", "singular-infinite", "none",
        "singular-single"],
}


@pytest.fixture(scope="module")
def printed(book, browser, tmp_path_factory):
    out = tmp_path_factory.mktemp("pdf") / "robotics1-midterm-2024-11-22.pdf"
    info = pdf_tool.make_pdf(book, out, ROOT / "_toc.yml", browser=browser)
    return out, info, PdfReader(out)


def _text(reader, first, last):
    text = "\n".join(reader.pages[k].extract_text() for k in range(first, last))
    return text.replace("\u2212", "-")


def test_pdf_pages_a4_numbered(printed):
    out, info, reader = printed
    assert out.name == "robotics1-midterm-2024-11-22.pdf" and info["pages"] == len(reader.pages) > 20
    n = len(reader.pages)
    for k, page in enumerate(reader.pages, start=1):
        w, h = float(page.mediabox.width), float(page.mediabox.height)
        assert abs(w - 595.3) < 1.5 and abs(h - 841.9) < 1.5, f"page {k} is {w} x {h} pt, not A4"
        assert re.search(rf"\b{k} / {n}\b", page.extract_text()), f"page {k} has no number '{k} / {n}'"


def test_pdf_has_every_chapter_in_order(printed):
    _, info, reader = printed
    titles = [t for t, _ in info["chapters"]]
    assert len(titles) == 6 and titles[0].startswith("Robotics 1")
    assert [int(re.match(r"Exercise (\d)", t).group(1)) for t in titles[1:]] == [1, 2, 3, 4, 5]
    starts = [s for _, s in info["chapters"]]
    assert starts == sorted(starts) and len(set(starts)) == 6
    outline = [o.title for o in reader.outline]
    assert outline == titles


def test_pdf_holds_every_answer_in_its_chapter(printed):
    _, info, reader = printed
    starts = [s for _, s in info["chapters"]] + [len(reader.pages)]
    for k in range(1, 6):
        text = _text(reader, starts[k], starts[k + 1])
        flat = re.sub(r"\s+", "", text)
        missing = [a for a in ANSWERS[k] if a not in text and a not in flat]
        assert not missing, f"Exercise {k}: answers not in its pages of the PDF: {missing}"


def test_pdf_solutions_open_animations_as_strips(printed):
    _, info, reader = printed
    text = _text(reader, 0, len(reader.pages))
    assert "Click to show" not in text and "Show code cell source" not in text
    assert info["strips"] >= 5
    assert len(re.findall(r"frame 1 of \d+", text)) == info["strips"]
    # the widgets' static stand-ins are figures, printed with their captions
    for caption in ("Fig. E1.", "Fig. E3.", "Fig. E4.", "Fig. E5."):
        assert caption in text, f"no {caption} figure in the PDF"
    assert "Check your answers" not in text
