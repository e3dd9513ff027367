"""The solved exam as a PDF: ``./run pdf``.

Prints the built pages of the exam (the introduction and the five chapters,
in the order of _toc.yml) with Debian's Chromium through playwright, the
browser the tests use, offline (file://, every other request aborted): A4,
the book's own print styles (_static/print.css) and preparation
(_static/print.js: solutions open, each animation as a strip of key frames,
wide formulas fitted). Folded set-up and plotting code stays folded (out of
the paper); the widgets' static stand-ins are figures and print as such.
Each page is printed as a tagged PDF (Chromium's structure tree: headings,
paragraphs, lists, figures with their alt text, in reading order). The pages
are merged with pypdf, structure trees included (``merge``: one Document with
a Part per page, the parent trees renumbered, the links' named destinations
made explicit), numbered "k / N" at the foot (a page-number layer printed by
the same Chromium, marked as a pagination artifact, outside the structure),
with an outline of the chapters and, under each, its steps (the headings of
the page, at their place).

Writes ``_build/pdf/robotics1-midterm-2024-11-22.pdf`` (or ``--out``) from
``_build/html`` (or ``--html``), and a copy into that folder, beside
``index.html``, where the introduction links it; ``./run pdf`` builds the book
first when there is none. Before printing, every page is checked for content wider than
the paper (it would be cut at the margin): any such element stops the tool.
"""

from __future__ import annotations

import argparse
import io
import os
import pathlib
import shutil
import sys
import time

import yaml

ROOT = pathlib.Path(__file__).resolve().parents[1]

from tools.book_pages import settle  # noqa: E402  (the browser tests' wait: MathJax, fonts, images)
from robotics1.paper import offline_context  # noqa: E402  (the one offline print context)

OUT = ROOT / "_build" / "pdf" / "robotics1-midterm-2024-11-22.pdf"
CHROMIUM = os.environ.get("ROBOTICS1_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
ARGS = ["--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--host-resolver-rules=MAP * ~NOTFOUND"]
MARGIN = {"top": "14mm", "bottom": "17mm", "left": "13mm", "right": "13mm"}   # as print.css's @page
A4_CSS_PX = 794          # 210 mm at 96 px per inch: the layout width the print uses
TITLE = "Robotics 1 — Midterm of 22 November 2024, solved"


def exam_pages(toc_path: pathlib.Path = ROOT / "_toc.yml") -> list[str]:
    """The root page and the chapters of the exam's part (or every chapter before Practice)."""
    toc = yaml.safe_load(toc_path.read_text())
    pages = [str(pathlib.PurePosixPath(toc["root"]).with_suffix(""))]
    if "parts" in toc:
        part = next(p for p in toc["parts"] if "exam" in p.get("caption", "").lower())
        chapters = part["chapters"]
    else:
        chapters = [c for c in toc["chapters"] if "exercise" in c["file"]]
    return pages + [str(pathlib.PurePosixPath(c["file"]).with_suffix("")) for c in chapters]


OVERFLOW = """() => {
    const article = document.querySelector('.bd-article');
    const right = article.getBoundingClientRect().right + 1;
    const bad = [];
    for (const el of article.querySelectorAll('*')) {
        const r = el.getBoundingClientRect();
        if (r.width === 0 || !el.checkVisibility() || el.closest('mjx-assistive-mml')) continue;
        if (r.right > right) bad.push(`${el.tagName.toLowerCase()}.${[...el.classList].join('.')} ` +
                                      `${Math.round(r.right - right)} px: ${(el.textContent || '').trim().slice(0, 40)}`);
    }
    return bad.slice(0, 10);
}"""


# The page's headings under its title, for the outline: level, the id of the
# section they head (Chromium's named destination) and their text, a formula as
# plain text from its MathML (R_if, (ϕ,χ,ψ)).
HEADINGS = """() => {
    const plain = n => {
        if (n.nodeType === Node.TEXT_NODE) return n.textContent;
        const kids = [...n.childNodes].map(plain);
        switch ((n.localName || '').toLowerCase()) {
            case 'msub': return kids[0] + '_' + kids[1];
            case 'msup': return kids[0] + '^' + kids[1];
            case 'msubsup': return kids[0] + '_' + kids[1] + '^' + kids[2];
            case 'mfrac': return kids[0] + '/' + kids[1];
            case 'msqrt': return '√' + kids.join('');
            default: return kids.join('');
        }
    };
    const text = n => {
        if (n.nodeType !== Node.ELEMENT_NODE) return n.nodeType === Node.TEXT_NODE ? n.textContent : '';
        if (n.classList.contains('headerlink')) return '';
        if (n.localName === 'mjx-container') {
            const mml = n.querySelector('mjx-assistive-mml math');
            return mml ? plain(mml) : n.textContent;
        }
        return [...n.childNodes].map(text).join('');
    };
    return [...document.querySelectorAll('.bd-article section > :is(h2, h3)')]
        .filter(h => h.checkVisibility())
        .map(h => ({level: Number(h.tagName[1]) - 1, id: h.parentElement.id,
                    title: text(h).replace(/\\s+/g, ' ').trim()}));
}"""


def print_pages(html: pathlib.Path, pages: list[str], browser=None):
    """Each page printed to PDF bytes, [(name, title, bytes, facts)], and the page-number layer.

    ``facts`` holds, besides the preparation's counts, ``headings``: the
    page's headings under its title (``HEADINGS``), for the outline.

    ``browser``: a playwright Chromium already running (the browser tests
    pass theirs); by default one is started here."""
    if browser is not None:
        return _print_with(browser, html, pages)
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS, headless=True)
        try:
            return _print_with(browser, html, pages)
        finally:
            browser.close()


def _print_with(browser, html, pages):
    out = []
    context, blocked = offline_context(browser, A4_CSS_PX)
    try:
        for name in pages:
            page = context.new_page()
            page.goto((html / f"{name}.html").as_uri(), wait_until="load")
            settle(page)
            page.emulate_media(media="print")
            facts = page.evaluate("""async () => {
                if (!window.robotics1PreparePrint) return null;
                await window.robotics1PreparePrint();   // solutions open, then every formula typeset
                return {strips: document.querySelectorAll('.print-strip').length,
                        animations: document.querySelectorAll('.animation').length,
                        solutions: document.querySelectorAll('.admonition.solution').length,
                        closed: document.querySelectorAll('.admonition.toggle-hidden').length};
            }""")
            if facts is None:
                raise SystemExit(f"{name}: the page has no _static/print.js (rebuild the book: ./run build)")
            settle(page)          # the strips' images
            wide = page.evaluate(OVERFLOW)
            if wide:
                raise SystemExit(f"{name}: content wider than the paper (it would be cut): {wide}")
            if facts["strips"] != facts["animations"] or facts["closed"]:
                raise SystemExit(f"{name}: not ready for paper: {facts}")
            heading = page.evaluate("() => (document.querySelector('.bd-article h1') || {}).textContent || ''")
            facts["headings"] = page.evaluate(HEADINGS)
            # tagged: the structure tree; no outline here (merge builds the whole book's)
            pdf = page.pdf(format="A4", print_background=True, margin=MARGIN, prefer_css_page_size=True,
                           tagged=True, outline=False)
            out.append((name, heading.replace("#", "").strip() or page.title(), pdf, facts))
            page.close()
        if blocked:
            raise SystemExit(f"requests to the network while printing: {blocked[:5]}")
        numbers = _page_numbers(context, sum(_count(p) for _, _, p, _ in out))
    finally:
        context.close()
    return out, numbers


def _count(pdf: bytes) -> int:
    from pypdf import PdfReader

    return len(PdfReader(io.BytesIO(pdf)).pages)


def _page_numbers(context, total: int) -> bytes:
    """A PDF of ``total`` A4 pages, each with only its number "k / N" at the foot."""
    body = "".join(f'<section><span>{k} / {total}</span></section>' for k in range(1, total + 1))
    html = ("<!doctype html><html><head><meta charset='utf-8'><style>"
            "@page { size: A4; margin: 0 } html, body { margin: 0 } "
            "section { height: 297mm; position: relative; page-break-after: always; break-after: page } "
            "section:last-child { page-break-after: auto; break-after: auto } "
            "span { position: absolute; bottom: 7mm; left: 0; right: 0; text-align: center; "
            "font: 9pt sans-serif; color: #444 }"
            f"</style></head><body>{body}</body></html>")
    page = context.new_page()
    page.set_content(html)
    pdf = page.pdf(format="A4", margin={"top": "0", "bottom": "0", "left": "0", "right": "0"},
                   prefer_css_page_size=True)
    page.close()
    return pdf


def merge(printed, numbers: bytes, out: pathlib.Path) -> dict:
    """One tagged PDF of the printed pages, numbered, with an outline of chapters and steps.

    pypdf's own ``append`` drops the structure trees (and the pages'
    /StructParents), so each page's PDF is merged here by hand: its pages
    are cloned with their annotations, then its structure tree (whose
    references to pages, links and marked content follow the clones), which
    becomes a Part of the book's one Document; the parent-tree keys of each
    page are shifted past those of the pages before it. A link's named
    destination (a section of the same page: "summary" is in every chapter)
    becomes an explicit one."""
    from pypdf import PdfReader, PdfWriter
    from pypdf.generic import (ArrayObject, BooleanObject, DictionaryObject, Fit, NameObject,
                               NumberObject, TextStringObject)

    writer = PdfWriter()
    readers, starts, parts, nums = [], [], [], []
    lang = None
    next_key = 0
    for name, title, pdf, facts in printed:
        reader = PdfReader(io.BytesIO(pdf))
        readers.append(reader)        # alive until the end: pypdf maps clones by id(reader)
        start = len(writer.pages)
        starts.append((title, start))
        src = reader.root_object
        lang = lang or src.get("/Lang")
        shift = next_key
        cloned = [writer.add_page(page) for page in reader.pages]
        dests = {}
        for key, dest in reader.named_destinations.items():
            k = reader.get_destination_page_number(dest)
            if k is not None and k >= 0:
                dests[key.lstrip("/")] = (start + k, dest)
        for source, page in zip(reader.pages, cloned):
            if "/StructParents" in source:
                page[NameObject("/StructParents")] = NumberObject(source["/StructParents"] + shift)
            for annot in page.get("/Annots", []):
                annot = annot.get_object()
                if "/StructParent" in annot:
                    annot[NameObject("/StructParent")] = NumberObject(annot["/StructParent"] + shift)
                target = annot.get("/Dest")
                if isinstance(target, str) and target.lstrip("/") in dests:
                    number, dest = dests[target.lstrip("/")]
                    annot[NameObject("/Dest")] = ArrayObject(
                        [writer.pages[number].indirect_reference, NameObject("/XYZ"),
                         NumberObject(0), _num(dest.get("/Top")), NumberObject(0)])
        tree = src.get("/StructTreeRoot")
        if tree is None:
            raise SystemExit(f"{name}: Chromium printed no structure tree (tagged=True)")
        tree = tree.indirect_reference.clone(writer).get_object()    # after the pages: /Pg follows them
        kids = tree["/K"] if isinstance(tree["/K"], list) else [tree.raw_get("/K")]
        for kid in kids:
            part = kid.get_object()
            if part.get("/S") == "/Document":
                part[NameObject("/S")] = NameObject("/Part")     # a chapter of the book's one Document
            parts.append(kid if hasattr(kid, "idnum") else writer._add_object(part))
        for key, value in _number_tree(tree["/ParentTree"]):
            nums += [NumberObject(key + shift), value]
        next_key = shift + int(tree.get("/ParentTreeNextKey", 0))
        facts["dests"] = dests

    layer = PdfWriter(clone_from=io.BytesIO(numbers)).pages      # a writer's: _as_artifact edits them
    if len(layer) != len(writer.pages):
        raise SystemExit(f"page numbers: {len(layer)} for {len(writer.pages)} pages")
    for page, number in zip(writer.pages, layer):
        _as_artifact(number)
        page.merge_page(number)

    root = writer._root_object
    tree = DictionaryObject({NameObject("/Type"): NameObject("/StructTreeRoot")})
    tree_ref = writer._add_object(tree)
    document = DictionaryObject({NameObject("/Type"): NameObject("/StructElem"),
                                 NameObject("/S"): NameObject("/Document"),
                                 NameObject("/P"): tree_ref, NameObject("/K"): ArrayObject(parts)})
    if lang:
        document[NameObject("/Lang")] = TextStringObject(lang)
    document_ref = writer._add_object(document)
    for part in parts:
        part.get_object()[NameObject("/P")] = document_ref
    tree[NameObject("/K")] = document_ref
    tree[NameObject("/ParentTree")] = writer._add_object(DictionaryObject({NameObject("/Nums"): ArrayObject(nums)}))
    tree[NameObject("/ParentTreeNextKey")] = NumberObject(next_key)
    # Chromium writes PDF 2.0's Strong and Em; a PDF 1.7 reader knows them as Span
    tree[NameObject("/RoleMap")] = DictionaryObject({NameObject("/Strong"): NameObject("/Span"),
                                                     NameObject("/Em"): NameObject("/Span")})
    root[NameObject("/StructTreeRoot")] = tree_ref
    root[NameObject("/MarkInfo")] = DictionaryObject({NameObject("/Marked"): BooleanObject(True)})
    if lang:
        root[NameObject("/Lang")] = TextStringObject(lang)
    root[NameObject("/ViewerPreferences")] = DictionaryObject({NameObject("/DisplayDocTitle"): BooleanObject(True)})

    outline = []
    for (title, start), (name, _, _, facts) in zip(starts, printed):
        chapter = writer.add_outline_item(title=title, page_number=start)
        steps = []
        parents = {0: chapter}
        for h in facts["headings"]:
            if h["id"] not in facts["dests"]:
                raise SystemExit(f"{name}: no destination for the heading {h['title']!r} (#{h['id']})")
            number, dest = facts["dests"][h["id"]]
            item = writer.add_outline_item(title=h["title"], page_number=number,
                                           parent=parents.get(h["level"] - 1, chapter),
                                           fit=Fit.xyz(left=0, top=_num(dest.get("/Top")), zoom=0))
            parents[h["level"]] = item
            steps.append((h["title"], number))
        outline.append((title, start, steps))
    writer.page_mode = "/UseOutlines"
    writer.add_metadata({"/Title": TITLE, "/Author": "The Robotics 1 book authors"})
    writer.compress_identical_objects(remove_duplicates=True, remove_unreferenced=True)   # shared fonts once
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out, "wb") as f:
        writer.write(f)
    return {"pages": len(writer.pages), "chapters": starts, "outline": outline}


def _num(value):
    from pypdf.generic import FloatObject, NullObject

    return NullObject() if value is None else FloatObject(float(value))


def _number_tree(node):
    """The (key, value) pairs of a PDF number tree (its /Nums, and its /Kids' in order)."""
    node = node.get_object()
    nums = node.get("/Nums", [])
    for k in range(0, len(nums), 2):
        yield int(nums[k]), nums[k + 1]
    for kid in node.get("/Kids", []):
        yield from _number_tree(kid)


def _as_artifact(page) -> None:
    """The page's content marked as a pagination artifact (the page number: no part of the text)."""
    from pypdf.generic import DictionaryObject, NameObject

    content = page.get_contents()
    content.operations = ([([NameObject("/Artifact"),
                             DictionaryObject({NameObject("/Type"): NameObject("/Pagination"),
                                               NameObject("/Subtype"): NameObject("/Footer")})], b"BDC")]
                          + content.operations + [([], b"EMC")])
    page.replace_contents(content)


def make_pdf(html: pathlib.Path = ROOT / "_build" / "html", out: pathlib.Path = OUT,
             toc: pathlib.Path = ROOT / "_toc.yml", browser=None) -> dict:
    if not (html / "index.html").exists():
        raise SystemExit(f"no built book in {html} (./run build)")
    t0 = time.perf_counter()
    printed, numbers = print_pages(html, exam_pages(toc), browser)
    info = merge(printed, numbers, out)
    # a copy beside the book's index.html, where the introduction links it
    shutil.copyfile(out, html / OUT.name)
    info["seconds"] = time.perf_counter() - t0
    info["bytes"] = out.stat().st_size
    info["strips"] = sum(f["strips"] for *_, f in printed)
    return info


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--html", type=pathlib.Path, default=ROOT / "_build" / "html")
    ap.add_argument("--out", type=pathlib.Path, default=OUT)
    args = ap.parse_args(argv)
    info = make_pdf(args.html, args.out)
    print(f"wrote {args.out}: {info['pages']} A4 pages, {info['bytes'] / 1e6:.2f} MB, "
          f"{info['strips']} animations as key-frame strips, {info['seconds']:.1f} s")
    for title, start, steps in info["outline"]:
        print(f"  p. {start + 1:>3}  {title}")
        for step, number in steps:
            print(f"  p. {number + 1:>3}      {step}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
