"""The built book as its readers meet it: offline, complete, solutions hidden until asked.

Every test runs on a copy of the build opened from disk (``file://``) with the
network blocked (see ``conftest.py``). Page-by-page tests are parametrized
over the pages of ``_toc.yml``.
"""

from __future__ import annotations

import functools
import json
import pathlib
import re
import urllib.parse

import pytest
from bs4 import BeautifulSoup

from tools.book_pages import PAGES, ROOT, WEIGHTS, is_chapter, local_path, settle, url_of

MAX_PAGE_BYTES = 3_000_000   # a page with everything it loads: its HTML, images, theme, MathJax, fonts
EXAM_FIGURES = range(1, 8)   # the exam's own figures are Fig. 1 ... Fig. 7
# Marks of the PDF conversion that must not reach the book (exam README).
CONVERSION_MARKS = re.compile(r"oldsymbol|(?<![a-z\\])egin\{")
# TeX that MathJax did not typeset: \( \) \[ \] $$, a $...$ pair (also across a line
# break), or a TeX command that only math has.
RAW_MATH = re.compile(r"\\\(|\\\)|\\\[|\\\]|\$\$|\$(?=\S)[^$]{1,300}?(?<=\S)\$"
                      r"|\\(?:begin|end|frac|boldsymbol|mathbf|mathrm|theta|alpha|cdot|dot)\b")
WIDGET_MARKS = ("application/vnd.jupyter.widget-view+json", "application/vnd.jupyter.widget-state+json",
                "@jupyter-widgets", "jupyter-widgets", "embed-amd", "require.min.js", "requirejs")


@functools.lru_cache(maxsize=None)
def soup_of(book: pathlib.Path, page_name: str) -> BeautifulSoup:
    """The parsed HTML of a built page (parsed once; the tests only read it)."""
    return BeautifulSoup((book / f"{page_name}.html").read_text(encoding="utf-8"), "html.parser")


def chapter_number(page_name: str) -> str | None:
    m = re.fullmatch(r".*exercise(\d+)", page_name)
    return m.group(1) if m else None


# ---------------------------------------------------------------- the build itself

def test_every_toc_page_is_built(book):
    missing = [p for p in PAGES if not (book / f"{p}.html").exists()]
    assert not missing, f"pages of _toc.yml missing from the build: {missing}"


def test_build_is_self_contained(book):
    """No symlink and no machine path in the build: it works wherever it is copied."""
    links = [str(p.relative_to(book)) for p in book.rglob("*") if p.is_symlink()]
    assert not links, f"symlinks in the build (they break when it is copied): {links[:5]}"
    for page in book.rglob("*.html"):
        text = page.read_text(encoding="utf-8", errors="replace")
        assert str(ROOT) not in text, f"{page.relative_to(book)} contains the machine path {ROOT}"


def test_index_opens_the_book(fresh):
    """index.html (what the README says to open) leads to the first page."""
    visit = fresh("index", wait=False)
    visit.page.wait_for_url(f"**/{PAGES[0]}.html")
    settle(visit.page)
    assert visit.page.url.endswith(f"{PAGES[0]}.html")
    problems = visit.problems()
    assert not problems, "; ".join(problems)


@pytest.mark.parametrize("name", ["genindex", "py-modindex", "search"])
def test_generated_pages_load_cleanly(fresh, book, name):
    """The pages Sphinx adds (index of names, module index, search) load as cleanly."""
    if not (book / f"{name}.html").exists():
        pytest.skip(f"no {name}.html in this build")
    problems = fresh(name).problems()
    assert not problems, f"{name}: " + "; ".join(problems)


def test_no_page_links_an_external_resource(book, page_name):
    """Scripts, stylesheets, images, fonts and frames all come from the book itself."""
    soup = soup_of(book, page_name)
    external = []
    for tag, attr in (("script", "src"), ("link", "href"), ("img", "src"), ("iframe", "src"),
                      ("source", "src"), ("video", "src"), ("audio", "src"), ("embed", "src")):
        for el in soup.find_all(tag):
            value = el.get(attr) or ""
            if tag == "link" and not set(el.get("rel") or []) & {"stylesheet", "preload", "icon", "modulepreload"}:
                continue
            if re.match(r"(https?:)?//", value):
                external.append(f"<{tag} {attr}={value}>")
    inline = " ".join(s.get_text() for s in soup.find_all("script"))
    external += re.findall(r"https?://[^\s\"']*(?:unpkg|jsdelivr|cdnjs|thebe|binder)[^\s\"']*", inline)
    assert not external, f"{page_name} loads from the internet: {external}"


def test_api_page_documents_every_module(book):
    """book/api.md lists every public module of robotics1 (a new module needs its section)."""
    import pkgutil

    import robotics1

    modules = {"robotics1"} | {m.name for m in pkgutil.walk_packages(robotics1.__path__, "robotics1.")}
    public = {m for m in modules if not any(part.startswith("_") for part in m.split(".")[1:])}
    api = next((p for p in PAGES if p.endswith("api")), None)
    assert api, "the table of contents has no API page (book/api)"
    ids = {el.get("id") for el in soup_of(book, api).find_all(id=re.compile(r"^module-robotics1"))}
    missing = sorted(m for m in public - {"robotics1"} if f"module-{m}" not in ids)
    assert not missing, f"book/api.md has no automodule for: {missing}"


# ---------------------------------------------------------------- each page in the browser

def test_page_loads_cleanly(visits, page_name):
    """No console error, no failed request, no request to the network."""
    visit = visits(page_name)
    assert visit.page.title(), f"{page_name} has no title"
    problems = visit.problems()
    assert not problems, f"{page_name}: " + "; ".join(problems)


def test_math_is_typeset(pages, book, page_name):
    """Every formula outside the solutions is typeset when the page has loaded; those inside a
    solution are typeset lazily (ui/lazy), and all of them once every solution is open; none
    has an error, and no raw TeX is left in the text."""
    waiting = pages(page_name).page.evaluate("""() => [...document.querySelectorAll('.bd-article .math')]
        .filter(m => !m.closest('.solution') && !m.querySelector('mjx-container mjx-math'))
        .map(m => m.textContent.slice(0, 80))""")
    assert not waiting, f"{page_name}: math outside the solutions not typeset at load: {waiting[:5]}"
    page = pages(page_name, state="open").page
    stats = page.evaluate("""() => {
        const maths = [...document.querySelectorAll('.bd-article .math')];
        const article = document.querySelector('.bd-article').cloneNode(true);
        article.querySelectorAll('pre, code, script, style, textarea, mjx-container, mjx-assistive-mml, .highlight, .sig')
               .forEach(e => e.remove());
        return {
            math: maths.length,
            // typeset: MathJax's output (mjx-math), not a lazy placeholder (mjx-lazy)
            typeset: maths.filter(m => m.querySelector('mjx-container mjx-math')).length,
            untypeset: maths.filter(m => !m.querySelector('mjx-container mjx-math')).map(m => m.textContent.slice(0, 80)),
            errors: [...document.querySelectorAll('mjx-merror')].map(e => e.textContent.slice(0, 80)),
            text: article.innerText,
        };
    }""")
    assert stats["typeset"] == stats["math"], f"{page_name}: math left untypeset: {stats['untypeset'][:5]}"
    assert not stats["errors"], f"{page_name}: MathJax errors: {stats['errors'][:5]}"
    raw = sorted({m.group(0)[:60] for m in RAW_MATH.finditer(stats["text"])})
    assert not raw, f"{page_name}: raw TeX left in the text: {raw[:5]}"
    marks = sorted({stats['text'][max(m.start() - 20, 0):m.end() + 20] for m in CONVERSION_MARKS.finditer(stats["text"])})
    assert not marks, f"{page_name}: PDF-conversion marks in the text: {marks[:5]}"
    if is_chapter(book, page_name):
        assert stats["math"] > 0, f"{page_name}: expected typeset math, found none"


def test_every_image_loads(visits, page_name):
    page = visits(page_name).page
    broken = page.evaluate("""() => [...document.images]
        .filter(img => !(img.complete && img.naturalWidth > 0))
        .map(img => img.getAttribute('src') ? img.getAttribute('src').slice(0, 100) : '#' + img.id)""")
    assert not broken, f"{page_name}: images that did not load: {broken}"


def test_page_weight(visits, book, page_name):
    """Each page, with everything it loads, stays under 3 MB (issue 11: "in all, shared
    assets included").

    Measured as the bytes on disk of every file the browser read to show the
    page: the page's own (its HTML, with the embedded animation frames, and
    its images) and the shared theme, MathJax and fonts.
    """
    visit = visits(page_name)
    files = {p.resolve() for p in (local_path(u) for u in visit.requests) if p is not None and p.is_file()}
    static = (book / "_static").resolve()
    own = sum(p.stat().st_size for p in files if static not in p.parents)
    total = sum(p.stat().st_size for p in files)
    WEIGHTS[page_name] = {"own": own, "total": total}
    assert total < MAX_PAGE_BYTES, (f"{page_name}: {total / 1e6:.2f} MB in all, {own / 1e6:.2f} MB of it its own "
                                    "HTML, images and animations (max 3 MB)")


def test_figures_numbered_and_captioned(visits, book, page_name):
    """Every figure has a caption starting "Fig. " with the exam's number (1-7) or the book's
    own (E<N>.<k> in chapter N), the visible caption shows that number only (Sphinx's
    sequential one is hidden), every figure is referenced from the text, and every image a
    code cell outputs is such a figure."""
    page = visits(page_name).page
    figures = page.evaluate("""() => [...document.querySelectorAll('.bd-article figure')].map(f => ({
        id: f.id,
        caption: f.querySelector('figcaption .caption-text') ? f.querySelector('figcaption .caption-text').textContent.trim() : null,
        numbered: [...f.querySelectorAll('figcaption .caption-number')]
                  .some(n => getComputedStyle(n).display !== 'none'),
    }))""")
    n = chapter_number(page_name)
    own = rf"E{n}\.[1-9][0-9]*" if n else r"E[1-9][0-9]*\.[1-9][0-9]*"
    pattern = re.compile(rf"Fig\. (?:[{EXAM_FIGURES[0]}-{EXAM_FIGURES[-1]}]|{own})(?=[\s—:.,])")
    for f in figures:
        where = f"{page_name}#{f['id']}"
        assert f["caption"], f"{where}: figure without a caption"
        assert f["caption"].startswith("Fig. "), f"{where}: caption does not start with 'Fig. ': {f['caption'][:60]!r}"
        assert pattern.match(f["caption"]), \
            f"{where}: caption number is neither the exam's (Fig. 1-7) nor Fig. E{n or '<N>'}.<k>: {f['caption'][:60]!r}"
        assert not f["numbered"], f"{where}: Sphinx's own figure number is shown (the rule of _static/book.css is lost)"
    referenced = all_internal_targets(book)
    unreferenced = [f["id"] for f in figures if f["id"] and (page_name, f["id"]) not in referenced]
    assert not unreferenced, f"{page_name}: figures not referenced from the text: {unreferenced}"
    bare = page.evaluate("""() => [...document.querySelectorAll('.bd-article .cell_output img')]
        .filter(img => !img.closest('figure') && !img.closest('.animation'))
        .map(img => (img.getAttribute('src') || '').slice(-40))""")
    assert not bare, f"{page_name}: output images without a figure caption: {bare}"


def hrefs(book: pathlib.Path, page_name: str, selector: str) -> list[str]:
    """The links of a built page that match ``selector``, as the browser resolves them (a.href:
    absolute file:// URLs). Read from the HTML, so that a test of one page needs no other page
    loaded in its browser (the theme writes these links into the HTML; no script makes them)."""
    base = url_of(book, page_name)
    return [urllib.parse.urljoin(base, a["href"]) for a in soup_of(book, page_name).select(selector)]


@functools.lru_cache(maxsize=None)
def all_internal_targets(book: pathlib.Path) -> frozenset[tuple[str, str]]:
    """(page, anchor) of every link in the text of the book's pages."""
    by_url = {url_of(book, name): name for name in PAGES}
    targets = set()
    for name in PAGES:
        for href in hrefs(book, name, ".bd-article a[href]"):
            url, _, anchor = href.partition("#")
            if anchor and url in by_url:
                targets.add((by_url[url], anchor))
    return frozenset(targets)


def test_no_widgets_in_the_static_pages(visits, book, page_name):
    """Widgets have static stand-ins: no widget view is left in a page and no widget JS loads."""
    html = (book / f"{page_name}.html").read_text(encoding="utf-8")
    found = [mark for mark in WIDGET_MARKS if mark in html]
    assert not found, f"{page_name} contains widget output or widget JS: {found}"
    loaded = [u for u in visits(page_name).requests if any(m in u for m in WIDGET_MARKS)]
    assert not loaded, f"{page_name} loads widget JS: {loaded}"


WIDGET_CELL = re.compile(r"\bipywidgets\b|\binteract(?:ive)?\s*\(")


# Where the exam's figures belong (the exam and its solution, /work/shared/exam): Fig. 1 the
# cylinder (Exercise 2); Fig. 2 the PPR robot, Fig. 5 its DH frames, Fig. 6 its workspace
# (Exercise 3); Fig. 3 the gear train (Exercise 4); Fig. 4 the RPPR robot, Fig. 7 its DH
# frames (Exercise 5). Exercise 1 has none.
EXAM_FIGURES_OF_CHAPTER = {"1": set(), "2": {1}, "3": {2, 5, 6}, "4": {3}, "5": {4, 7}}


def test_exam_figures_each_drawn_once_in_their_chapter(book):
    """Each of the exam's figures is drawn exactly once, in its own chapter (of those in the book)."""
    seen: dict[int, list[str]] = {}
    for name in PAGES:
        for caption in soup_of(book, name).select(".bd-article figure figcaption .caption-text"):
            m = re.match(r"Fig\. ([1-9])\b", caption.get_text().strip())
            if m:
                seen.setdefault(int(m.group(1)), []).append(name)
    for name in PAGES:
        n = chapter_number(name)
        for fig in sorted(EXAM_FIGURES_OF_CHAPTER.get(n, set()) if n else set()):
            assert seen.get(fig) == [name], f"Fig. {fig} should be drawn once, in {name}; found in {seen.get(fig, [])}"
    stray = {fig: pages for fig, pages in seen.items()
             if any(fig not in EXAM_FIGURES_OF_CHAPTER.get(chapter_number(p) or "", set()) for p in pages)}
    assert not stray, f"exam figures outside their chapter: {stray}"


def test_widgets_have_static_stand_ins(visits, book, page_name):
    """A widget cell is removed from the page (tag remove-output) and the next code cell
    draws its stand-in: a captioned figure (a sweep over the slider's range) on the page."""
    if not is_chapter(book, page_name):
        pytest.skip("not a chapter")
    cells = json.loads((book / "_sources" / f"{page_name}.ipynb").read_text(encoding="utf-8"))["cells"]
    code = [c for c in cells if c["cell_type"] == "code"]
    figure_ids = set(visits(page_name).page.evaluate(
        "() => [...document.querySelectorAll('.bd-article figure[id]')].map(f => f.id)"))
    for k, cell in enumerate(code):
        source = "".join(cell["source"])
        if not WIDGET_CELL.search(source):
            continue
        where = f"{page_name}, widget cell {source.strip().splitlines()[0][:50]!r}"
        assert "remove-output" in cell.get("metadata", {}).get("tags", []), f"{where}: not tagged remove-output"
        assert k + 1 < len(code), f"{where}: no cell after it for the static stand-in"
        figure = code[k + 1].get("metadata", {}).get("mystnb", {}).get("figure", {})
        images = [o for o in code[k + 1].get("outputs", []) if "image/png" in o.get("data", {})
                  or "image/svg+xml" in o.get("data", {})]
        captioned, drawn = bool(figure.get("caption")), bool(images)
        assert captioned and drawn, (f"{where}: the next cell must draw the stand-in, a captioned figure "
                                     f"(caption: {captioned}, image output: {drawn})")
        name = figure.get("name", "")
        assert not name or name.replace("_", "-").lower() in {i.lower() for i in figure_ids}, \
            f"{where}: the stand-in figure {name!r} is not on the page"


def test_notebook_downloadable(book, page_name):
    if not is_chapter(book, page_name):
        pytest.skip("not a chapter")
    soup = soup_of(book, page_name)
    links = [a["href"] for a in soup.select("a.btn-download-source-button[href]")]
    assert any(h.endswith(".ipynb") for h in links), f"{page_name}: no .ipynb download link ({links})"
    href = next(h for h in links if h.endswith(".ipynb"))
    target = (book / f"{page_name}.html").parent / href
    assert target.is_file(), f"{page_name}: the download link {href} leads to no file"
    nb = json.loads(target.read_text(encoding="utf-8"))
    assert nb.get("cells"), f"{page_name}: the downloaded notebook has no cells"


def test_student_notebook_linked(book, page_name):
    """Each chapter and Practice page links its student notebook (robotics1.student), which the
    build put beside the pages: answer and check cells, no solution."""
    from robotics1.student import ROLE

    if not (is_chapter(book, page_name) or re.fullmatch(r".*practice/seed-\d+", page_name)):
        pytest.skip("not a chapter or a Practice set")
    links = [a["href"] for a in soup_of(book, page_name).select(".bd-article .r1-student-link a[download][href]")]
    assert len(links) == 1, f"{page_name}: expected one student notebook link, got {links}"
    target = (book / f"{page_name}.html").parent / links[0]
    assert target.is_file(), f"{page_name}: the student notebook link {links[0]} leads to no file"
    text = target.read_text(encoding="utf-8")
    roles = [c.get("metadata", {}).get(ROLE) for c in json.loads(text)["cells"]]
    assert roles.count("check") >= 3 and roles.count("answer") == roles.count("check"), f"{page_name}: {roles}"
    assert "solution-start" not in text, f"{page_name}: a solution is left in {links[0]}"


# ---------------------------------------------------------------- opening the solutions

def test_solutions_hidden_until_opened(pages, book, page_name):
    """Try first, then look: the statement and its figures are visible, each solution step is
    hidden until the reader opens it, and opens when clicked (``pages(..., state="open")`` is
    the page on which each toggle was clicked: what the solutions showed before and after)."""
    if not is_chapter(book, page_name):
        pytest.skip("not a chapter")
    page = pages(page_name).page
    statements = page.locator(".bd-article .exercise")
    assert statements.count() >= 1, f"{page_name}: no exercise statement"
    for k in range(statements.count()):
        assert statements.nth(k).is_visible(), f"{page_name}: statement {k} is hidden"
    hidden_figures = page.evaluate("""() => [...document.querySelectorAll('.bd-article figure')]
        .filter(f => !f.closest('.solution') && !(f.checkVisibility({checkOpacity: true, checkVisibilityCSS: true})
                                                   && f.getBoundingClientRect().height > 0))
        .map(f => f.id || f.textContent.slice(0, 60))""")
    assert not hidden_figures, f"{page_name}: figures outside the solutions are hidden: {hidden_figures}"
    opened = pages(page_name, state="open")
    before, after = opened.opening["before"], opened.opening["after"]
    assert before, f"{page_name}: no solution block"
    for sol in before:
        where = f"{page_name}: {sol['name']}"
        assert sol["dropdown"], f"{where} is not a dropdown (add ':class: dropdown')"
        assert sol["body"] >= 1, f"{where} is empty"
        assert sol["title"], f"{where}: its title is not visible"
        assert sol["shown"] == 0, f"{where} is visible before the reader opens it"
    for sol in after:
        assert sol["shown"] == sol["body"] and sol["expanded"] == "true", \
            f"{page_name}: {sol['name']} does not open when clicked: {sol}"
    problems = opened.problems()
    assert not problems, f"{page_name}: " + "; ".join(problems)


def test_math_of_a_closed_solution_is_typeset_when_opened(fresh):
    """MathJax typesets the solutions lazily (ui/lazy): a formula inside a closed solution
    waits as a placeholder, and is typeset when the reader opens the solution and it nears
    the screen (open_all_solutions, which the other tests use, typesets all at once)."""
    page = fresh("book/exercise5").page
    first = ".bd-article .solution.toggle-hidden"
    counts = """sel => { const s = document.querySelector(sel); const c = [...s.querySelectorAll('mjx-container')];
                         return [c.length, c.filter(e => e.querySelector('mjx-math')).length]; }"""
    n, typeset = page.evaluate(counts, first)
    assert n > 0 and typeset == 0, f"closed solution: {typeset} of {n} formulas typeset before it is opened"
    page.locator(f"{first} > .admonition-title .toggle-button").first.click()
    # the formulas near the screen are typeset (those far below it wait until scrolled to)
    page.wait_for_function(f"() => ({counts})('.bd-article .solution')[1] > 0", timeout=15_000)


def test_animations_play(pages, book, page_name):
    """Each embedded animation (matplotlib's JavaScript player) changes frame after Play (on the
    opened page: some animations sit in a solution)."""
    if 'class="animation"' not in (book / f"{page_name}.html").read_text(encoding="utf-8"):
        pytest.skip("no animation on this page")
    visit = pages(page_name, state="open")
    page = visit.page
    players = page.locator(".animation")
    # Each button shows its icon (_static/players.css: Font Awesome, shipped by the theme),
    # not the Unicode glyph of matplotlib's player, which many systems cannot draw.
    unlabelled = page.evaluate("""async () => {
        await document.fonts.load('900 14px "Font Awesome 6 Free"', '\\uf04b');
        const ok = document.fonts.check('900 14px "Font Awesome 6 Free"', '\\uf04b');
        return [...document.querySelectorAll('.animation .anim-buttons button')]
            .filter(b => !ok || ['none', 'normal', ''].includes(getComputedStyle(b, '::before').content))
            .map(b => b.title);
    }""")
    assert not unlabelled, f"{page_name}: player buttons without an icon: {sorted(set(unlabelled))}"
    for k in range(players.count()):
        player = players.nth(k)
        open_enclosing_toggles(page, player)
        player.scroll_into_view_if_needed()
        frame = player.locator("img").first
        before = frame.evaluate("img => img.src")
        assert before.startswith("data:image/"), f"{page_name}: animation {k} shows no frame"
        player.locator("button[title='Play']").click()
        page.wait_for_function("([img, src]) => img.src !== src", arg=[frame.element_handle(), before])
        player.locator("button[title='Pause']").click()
        assert frame.evaluate("img => img.complete && img.naturalWidth > 0"), \
            f"{page_name}: animation {k}: the next frame does not load"
    problems = visit.problems()
    assert not problems, f"{page_name}: " + "; ".join(problems)


def open_enclosing_toggles(page, locator) -> None:
    """Open the hidden solution blocks and collapsed <details> around an element, as a reader would."""
    ids = locator.evaluate("""el => {
        const ids = [];
        for (let a = el.parentElement; a; a = a.parentElement) {
            if (a.tagName === 'DETAILS') a.open = true;
            if (a.classList.contains('toggle-hidden') && a.id) ids.push(a.id);
        }
        return ids.reverse();
    }""")
    for ident in ids:
        page.locator(f"[id='{ident}'] > .admonition-title .toggle-button").click()


# ---------------------------------------------------------------- across pages

def test_navigation_next_and_previous(fresh, book):
    """Next links walk the table of contents in order, previous links walk it back, the
    sidebar lists every page, and following a link (a real click) opens the page."""
    links = {name: {"next": (hrefs(book, name, "a.right-next") or [None])[0],
                    "prev": (hrefs(book, name, "a.left-prev") or [None])[0],
                    "sidebar": [h.split("#")[0] for h in hrefs(book, name, "nav.bd-docs-nav a.reference.internal")]}
             for name in PAGES}
    for k, name in enumerate(PAGES):
        want_next = url_of(book, PAGES[k + 1]) if k + 1 < len(PAGES) else None
        want_prev = url_of(book, PAGES[k - 1]) if k > 0 else None
        assert links[name]["next"] == want_next, f"{name}: next link {links[name]['next']}, expected {want_next}"
        assert links[name]["prev"] == want_prev, f"{name}: previous link {links[name]['prev']}, expected {want_prev}"
        missing = [p for p in PAGES[1:] if url_of(book, p) not in links[name]["sidebar"]]
        assert not missing, f"{name}: the sidebar lacks {missing}"
    visit = fresh(PAGES[0])
    page = visit.page
    # each page settles (MathJax, fonts, images) before the next click: a click while a font
    # is still loading aborts that request (net::ERR_ABORTED), which is no missing file
    settle(page)
    page.locator("a.right-next").click()
    page.wait_for_url(url_of(book, PAGES[1]), wait_until="domcontentloaded")
    settle(page)
    page.locator("a.left-prev").click()
    page.wait_for_url(url_of(book, PAGES[0]), wait_until="domcontentloaded")
    settle(page)
    problems = visit.problems()
    assert not problems, "; ".join(problems)


def test_search_finds_denavit(fresh, book):
    visit = fresh("search", "?q=Denavit")
    page = visit.page
    page.wait_for_function("() => document.querySelectorAll('#search-results ul.search li').length > 0 "
                           "|| /found 0/.test(document.querySelector('#search-results')?.innerText || '')")
    hits = page.locator("#search-results ul.search li a")
    assert hits.count() >= 1, "the search page finds nothing for 'Denavit'"
    hits.first.click()
    page.wait_for_url(re.compile(r".*/book/.*\.html.*"), wait_until="domcontentloaded")
    assert "denavit" in page.locator(".bd-article").text_content().lower(), \
        f"the first hit {page.url} does not contain 'Denavit'"
    problems = visit.problems()
    assert not problems, "; ".join(problems)
