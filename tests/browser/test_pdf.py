"""`./run pdf`: the solved exam printed by Chromium (tools/pdf.py, tools.pdf) from the
built book, offline. The book is printed once per session (``printed_pdf``)
and every check reads that one file: its text (pypdf) holds every answer of
the official solution, each in its own chapter, with the solutions open; it
reads like a book (every heading whole on one page and followed there by the
first lines of what it heads, every figure's caption on its image's page);
and a screen reader can follow it (tagged: one structure tree over all the
pages, figures with their alt text; an outline of chapters and steps)."""

from __future__ import annotations

import dataclasses
import pathlib
import re
import unicodedata

import pytest
from bs4 import BeautifulSoup
from pypdf import PdfReader

from tools import pdf as pdf_tool
from tools.book_pages import TOC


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

# "Not the last text on its page": at least this many characters (spaces not
# counted) of what a heading heads follow it on its page, the solution box's
# title and the first line or two of its text (a line holds about 90).
FOLLOWING_CHARS = 40
# The most characters (spaces not counted) between two text pieces of one
# heading: a formula (the PDF's text of a typeset formula is its glyphs).
FORMULA_CHARS = 30


@pytest.fixture(scope="session")
def printed_pdf(book, browser, tmp_path_factory) -> pathlib.Path:
    """The book printed ONCE per session by tools/pdf.py, with the session's browser, always
    afresh into a temporary folder (never an old _build/pdf: it is what the book under test
    prints now). Every PDF check reads this one file."""
    out = tmp_path_factory.mktemp("pdf") / pdf_tool.OUT.name
    pdf_tool.make_pdf(book, out, TOC, browser=browser)
    return out


def _flat(text: str) -> str:
    """Text as compared: compatibility forms (ligatures "ﬁ" as "fi"), "-" for the minus sign, no spaces."""
    return re.sub(r"\s+", "", unicodedata.normalize("NFKC", text).replace("\u2212", "-"))


@dataclasses.dataclass
class Heading:
    page_name: str
    level: int                 # 1: the chapter's title, 2: a step or section
    text: str                  # as the page shows it, formulas as their TeX
    pieces: list[str]          # its text outside the formulas, _flat


@dataclasses.dataclass
class Printed:
    path: pathlib.Path
    reader: PdfReader
    texts: list[str]                      # each page's text, _flat, its number "k/N" taken off
    raw: list[str]                        # each page's text as pypdf extracts it
    chapters: list[tuple[str, int]]       # (title, first page index), from the outline
    headings: dict[str, list[Heading]]    # page name -> its headings, from the built HTML
    soups: dict[str, BeautifulSoup]


def _headings(soup: BeautifulSoup, page_name: str) -> list[Heading]:
    found = []
    for h in soup.select("article.bd-article section > h1, article.bd-article section > h2"):
        pieces, text = [""], []
        for node in h.descendants:
            if isinstance(node, str):
                parent = node.parent
                if parent.find_parent(class_="headerlink") or "headerlink" in (parent.get("class") or []):
                    continue
                in_math = parent.find_parent(class_="math") or "math" in (parent.get("class") or [])
                text.append(str(node))
                if in_math:
                    if pieces[-1]:
                        pieces.append("")
                else:
                    pieces[-1] += _flat(str(node))
        found.append(Heading(page_name, int(h.name[1]), " ".join("".join(text).split()),
                             [p for p in pieces if p]))
    return found


@pytest.fixture(scope="session")
def pdf(printed_pdf, book) -> Printed:
    reader = PdfReader(printed_pdf)
    n = len(reader.pages)
    raw = [page.extract_text().replace("\u2212", "-") for page in reader.pages]
    texts = []
    for k, text in enumerate(raw, start=1):
        flat = _flat(text)
        number = f"{k}/{n}"
        cut = flat.rfind(number)
        texts.append(flat[:cut] + flat[cut + len(number):] if cut >= 0 else flat)
    chapters = [(item.title, reader.get_destination_page_number(item))
                for item in reader.outline if not isinstance(item, list)]
    soups, headings = {}, {}
    for name in pdf_tool.exam_pages(TOC):
        soups[name] = BeautifulSoup((book / f"{name}.html").read_text(encoding="utf-8"), "html.parser")
        headings[name] = _headings(soups[name], name)
    return Printed(printed_pdf, reader, texts, raw, chapters, headings, soups)


def _text(pdf: Printed, first: int, last: int) -> str:
    return "\n".join(pdf.raw[first:last])


def _chapter_ranges(pdf: Printed) -> list[tuple[str, range]]:
    starts = [s for _, s in pdf.chapters] + [len(pdf.reader.pages)]
    return [(name, range(starts[k], starts[k + 1])) for k, name in enumerate(pdf.headings)]


def _find_whole(pieces: list[str], text: str, start: int) -> tuple[int, int] | None:
    """Where the pieces of a heading stand in ``text`` (at ``start`` or after) one after the
    other, at most a formula apart: (first index, end index), or None."""
    at = text.find(pieces[0], start)
    while at >= 0:
        end, ok = at + len(pieces[0]), True
        for piece in pieces[1:]:
            nxt = text.find(piece, end)
            if nxt < 0 or nxt - end > FORMULA_CHARS:
                ok = False
                break
            end = nxt + len(piece)
        if ok:
            return at, end
        at = text.find(pieces[0], at + 1)
    return None


@pytest.fixture(scope="session")
def heading_pages(pdf) -> dict[tuple[str, int], tuple[int, int]]:
    """For every heading of the printed pages ((page name, index) -> (PDF page index, characters
    after it on that page)), found in reading order; a heading found nowhere whole is a failure."""
    found, problems = {}, []
    for name, pages in _chapter_ranges(pdf):
        headings = pdf.headings[name]
        first = pages[0]
        cursor = (first, 0)
        # the page's print-only table of contents ("Contents", after the title) lists the
        # headings once before they head anything: read past it
        title = _find_whole(headings[0].pieces, pdf.texts[first], 0)
        contents = pdf.texts[first].find("Contents", title[1] if title else 0)
        if contents >= 0:
            end = contents + len("Contents")
            for h in headings[1:]:
                hit = _find_whole(h.pieces, pdf.texts[first], end)
                end = hit[1] if hit else end
            cursor = (first, end)
        for index, h in enumerate(headings):
            if index == 0:
                page, hit = first, title
            else:
                page, hit = cursor[0], None
                while page in pages:
                    hit = _find_whole(h.pieces, pdf.texts[page], cursor[1] if page == cursor[0] else 0)
                    if hit:
                        break
                    page += 1
            if not hit:
                problems.append(f"{name}: the heading {h.text!r} stands nowhere whole on one page "
                                f"(split across two pages?)")
                continue
            found[(name, index)] = (page, len(pdf.texts[page]) - hit[1])
            if index:
                cursor = (page, hit[1])
    assert not problems, "\n".join(problems)
    return found


def test_pdf_pages_a4_numbered(pdf):
    assert pdf.path.name == "robotics1-midterm-2024-11-22.pdf" and len(pdf.reader.pages) > 20
    n = len(pdf.reader.pages)
    for k, page in enumerate(pdf.reader.pages, start=1):
        w, h = float(page.mediabox.width), float(page.mediabox.height)
        assert abs(w - 595.3) < 1.5 and abs(h - 841.9) < 1.5, f"page {k} is {w} x {h} pt, not A4"
        assert re.search(rf"\b{k} / {n}\b", pdf.raw[k - 1]), f"page {k} has no number '{k} / {n}'"


def test_pdf_has_every_chapter_in_order(pdf):
    titles = [t for t, _ in pdf.chapters]
    assert len(titles) == 6 and titles[0].startswith("Robotics 1")
    assert [int(re.match(r"Exercise (\d)", t).group(1)) for t in titles[1:]] == [1, 2, 3, 4, 5]
    starts = [s for _, s in pdf.chapters]
    assert starts == sorted(starts) and len(set(starts)) == 6 and starts[0] == 0
    assert titles == [pdf.headings[name][0].text for name in pdf.headings]


def test_pdf_holds_every_answer_in_its_chapter(pdf):
    for k, (_, pages) in enumerate(_chapter_ranges(pdf)):
        if k == 0:
            continue
        text = _text(pdf, pages[0], pages[-1] + 1)
        flat = re.sub(r"\s+", "", text)
        missing = [a for a in ANSWERS[k] if a not in text and a not in flat]
        assert not missing, f"Exercise {k}: answers not in its pages of the PDF: {missing}"


def test_pdf_solutions_open_animations_as_strips(pdf):
    text = _text(pdf, 0, len(pdf.raw))
    assert "Click to show" not in text and "Show code cell source" not in text
    animations = sum(len(soup.select("article.bd-article .animation")) for soup in pdf.soups.values())
    assert animations >= 5
    assert len(re.findall(r"frame 1 of \d+", text)) == animations
    # the widgets' static stand-ins are figures, printed with their captions
    for caption in ("Fig. E1.", "Fig. E3.", "Fig. E4.", "Fig. E5."):
        assert caption in text, f"no {caption} figure in the PDF"
    assert "Check your answers" not in text


def test_pdf_headings_whole_and_followed_on_their_page(pdf, heading_pages):
    """Every heading of the printed pages stands whole on one page (none split across two),
    and is not the last text of its page: the first lines of what it heads follow it there."""
    headings = [(name, k, h) for name, hs in pdf.headings.items() for k, h in enumerate(hs)]
    assert len(headings) >= 6 + 5 * 5 and all(h.pieces for _, _, h in headings)
    footed = [f"{name}: {h.text!r} on page {heading_pages[(name, k)][0] + 1} "
              f"(only {heading_pages[(name, k)][1]} characters after it)"
              for name, k, h in headings if heading_pages[(name, k)][1] < FOLLOWING_CHARS]
    assert not footed, "headings left at a page's foot:\n" + "\n".join(footed)


def _walk(node, visit, page=None):
    """Every structure element under ``node``, depth first in reading order: visit(element, page)."""
    node = node.get_object()
    if not hasattr(node, "get"):
        return
    if "/Pg" in node:
        page = node.raw_get("/Pg").idnum
    if node.get("/Type") in ("/MCR", "/OBJR"):
        visit(node, page)
        return
    visit(node, page)
    kids = node.get("/K")
    if kids is None:
        return
    for kid in kids if isinstance(kids, list) else [kids]:
        if isinstance(kid, int):
            visit(kid, page)        # a marked-content id on ``page``
        else:
            _walk(kid, visit, page)


def _pages_under(node) -> set[int]:
    """The pages (object numbers) of every marked content under a structure element."""
    pages = set()

    def visit(el, page):
        if isinstance(el, int) or el.get("/Type") == "/MCR" or "/Pg" in el:
            if page is not None:
                pages.add(page)

    _walk(node, visit)
    return pages


def test_pdf_is_tagged_for_a_screen_reader(pdf):
    """One structure tree over every page (Chromium's of each printed page, kept by the merge):
    its references hold, every marked content of every page is in it, the chapters' titles are
    its H1s, and every figure of the book is a Figure with the image's alt text."""
    reader = pdf.reader
    root = reader.trailer["/Root"]
    marked = root.get("/MarkInfo", {}).get("/Marked")
    assert marked == True, "the PDF is not marked (untagged)"  # noqa: E712 (a pypdf BooleanObject: bool() is always True)
    assert str(root.get("/Lang", "")).startswith("en")
    tree = root["/StructTreeRoot"]
    pages = {page.indirect_reference.idnum: k for k, page in enumerate(reader.pages)}
    annots = {a.idnum for page in reader.pages for a in page.get("/Annots", [])}
    kinds, alts, bad = {}, [], []

    def visit(el, page):
        if isinstance(el, int):
            return
        if "/Pg" in el and el.raw_get("/Pg").idnum not in pages:
            bad.append(f"{el.get('/S')}: on a page that is not in the document")
        if el.get("/Type") == "/OBJR" and el.raw_get("/Obj").idnum not in annots:
            bad.append("a link's object is no annotation of a page")
        s = el.get("/S")
        if s:
            kinds[s] = kinds.get(s, 0) + 1
        if s == "/Figure" and el.get("/Alt"):
            alts.append(str(el["/Alt"]))

    _walk(tree.raw_get("/K"), visit)
    assert not bad, bad[:5]
    assert tree["/K"].get("/S") == "/Document"
    assert kinds.get("/Part") == len(pdf.headings) and kinds.get("/H1") == len(pdf.headings)
    assert kinds.get("/H2", 0) >= sum(len(hs) - 1 for hs in pdf.headings.values())
    # every page's marked content belongs to the tree (the parent tree, renumbered by the merge)
    nums = tree["/ParentTree"]["/Nums"]
    parents = {int(nums[k]): nums[k + 1] for k in range(0, len(nums), 2)}
    for k, page in enumerate(reader.pages, start=1):
        mcids = {int(m) for m in re.findall(rb"/MCID (\d+)", page.get_contents().get_data())}
        assert mcids, f"page {k}: no marked content"
        assert page.get("/StructParents") in parents, f"page {k}: not in the parent tree"
        owners = parents[page["/StructParents"]].get_object()
        orphans = [m for m in mcids if m >= len(owners) or owners[m] is None]
        assert not orphans, f"page {k}: marked content {orphans[:5]} in no structure element"
    # every image of the book with its alt text (an animation's: its strip's first frame's)
    html_alts = [img.get("alt", "") for soup in pdf.soups.values()
                 for img in soup.select("article.bd-article figure img, article.bd-article .cell_output img")]
    missing = [alt[:60] for alt in html_alts if alt and not any(alt in a for a in alts)]
    assert not missing, f"figures without their alt text in the PDF: {missing}"


def test_pdf_figure_captions_on_their_image_page(pdf):
    """Every figure with a caption (the structure's Figure holding a Caption) is printed with its
    caption on its image's page; as many as the book's captioned figures and key frames."""
    tree = pdf.reader.trailer["/Root"]["/StructTreeRoot"]
    number = {page.indirect_reference.idnum: k + 1 for k, page in enumerate(pdf.reader.pages)}
    figures, split = 0, []

    def visit(el, page):
        nonlocal figures
        if isinstance(el, int) or el.get("/S") != "/Figure":
            return
        kids = el.get("/K")
        kids = [k.get_object() for k in (kids if isinstance(kids, list) else [kids]) if not isinstance(k, int)]
        captions = [k for k in kids if hasattr(k, "get") and k.get("/S") == "/Caption"]
        if not captions:
            return
        figures += 1
        image = set().union(*[_pages_under(k) for k in kids if hasattr(k, "get") and k.get("/S") == "/Figure"])
        caption = set().union(*[_pages_under(c) for c in captions])
        if len(image | caption) != 1:
            split.append(f"pages {sorted(number[p] for p in image)} (image), "
                         f"{sorted(number[p] for p in caption)} (caption)")

    _walk(tree.raw_get("/K"), visit)
    in_html = sum(len(soup.select("article.bd-article figure figcaption")) for soup in pdf.soups.values())
    frames = len(re.findall(r"frame \d+ of \d+", _text(pdf, 0, len(pdf.raw))))
    assert figures == in_html + frames, (figures, in_html, frames)
    assert not split, "figures whose caption is not on their image's page:\n" + "\n".join(split)


def test_pdf_outline_of_chapters_and_steps(pdf, heading_pages):
    """The outline: one item per chapter at its first page, under it one per heading of the
    chapter, in order, titled with the heading's text and pointing at the page it is on."""
    reader = pdf.reader
    items = list(reader.outline)
    assert reader.trailer["/Root"].get("/PageMode") == "/UseOutlines"
    k = 0
    for name, pages in _chapter_ranges(pdf):
        chapter, children = items[k], items[k + 1] if k + 1 < len(items) and isinstance(items[k + 1], list) else []
        k += 2 if children else 1
        headings = pdf.headings[name]
        assert chapter.title == headings[0].text and reader.get_destination_page_number(chapter) == pages[0]
        assert len(children) == len(headings) - 1, (name, [c.title for c in children])
        for index, (child, h) in enumerate(zip(children, headings[1:]), start=1):
            title = _flat(child.title)
            assert _find_whole(h.pieces, title, 0), (child.title, h.text)
            assert reader.get_destination_page_number(child) == heading_pages[(name, index)][0], child.title
