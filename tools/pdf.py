"""The solved exam as a PDF: ``./run pdf``.

Prints the built pages of the exam (the introduction and the five chapters,
in the order of _toc.yml) with Debian's Chromium through playwright, the
browser the tests use, offline (file://, every other request aborted): A4,
the book's own print styles (_static/print.css) and preparation
(_static/print.js: solutions open, each animation as a strip of key frames,
wide formulas fitted). Folded set-up and plotting code stays folded (out of
the paper); the widgets' static stand-ins are figures and print as such.
The pages are merged with pypdf, numbered "k / N" at the foot (a page-number
layer printed by the same Chromium), with one bookmark per chapter.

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
sys.path.insert(0, str(ROOT / "tests" / "browser"))

from book_pages import settle  # noqa: E402  (the browser tests' wait: MathJax, fonts, images)

OUT = ROOT / "_build" / "pdf" / "robotics1-midterm-2024-11-22.pdf"
CHROMIUM = os.environ.get("ROBOTICS1_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
ARGS = ["--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--host-resolver-rules=MAP * ~NOTFOUND"]
MARGIN = {"top": "14mm", "bottom": "17mm", "left": "13mm", "right": "13mm"}   # as print.css's @page
A4_CSS_PX = 794          # 210 mm at 96 px per inch: the layout width the print uses
TIMEOUT_MS = 60_000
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


def print_pages(html: pathlib.Path, pages: list[str], browser=None):
    """Each page printed to PDF bytes, [(name, title, bytes, facts)], and the page-number layer.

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
    context = browser.new_context(offline=True, service_workers="block",
                                  viewport={"width": A4_CSS_PX, "height": 1123})
    context.set_default_timeout(TIMEOUT_MS)
    blocked = []

    def route(r):
        if r.request.url.startswith(("file:", "data:", "blob:", "about:")):
            r.continue_()
        else:
            blocked.append(r.request.url)
            r.abort("internetdisconnected")

    context.route("**/*", route)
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
            pdf = page.pdf(format="A4", print_background=True, margin=MARGIN, prefer_css_page_size=True)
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
    from pypdf import PdfReader, PdfWriter

    writer = PdfWriter()
    starts = []
    for name, title, pdf, _ in printed:
        starts.append((title, len(writer.pages)))
        writer.append(PdfReader(io.BytesIO(pdf)))
    layer = PdfReader(io.BytesIO(numbers)).pages
    if len(layer) != len(writer.pages):
        raise SystemExit(f"page numbers: {len(layer)} for {len(writer.pages)} pages")
    for page, number in zip(writer.pages, layer):
        page.merge_page(number)
    for title, start in starts:
        writer.add_outline_item(title=title, page_number=start)
    writer.add_metadata({"/Title": TITLE, "/Author": "The Robotics 1 book authors"})
    writer.compress_identical_objects(remove_duplicates=True, remove_unreferenced=True)   # shared fonts once
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out, "wb") as f:
        writer.write(f)
    return {"pages": len(writer.pages), "chapters": starts}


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
    for title, start in info["chapters"]:
        print(f"  p. {start + 1:>3}  {title}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
