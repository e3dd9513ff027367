"""What the browser tests share: the pages of the book, and how a page is opened and watched.

Imported by ``conftest.py`` (the fixtures) and ``test_book.py`` under this
module's own name, so that another ``conftest.py`` in the tree cannot shadow it.
"""

from __future__ import annotations

import dataclasses
import os
import pathlib
import shutil
import urllib.parse

import yaml

ROOT = pathlib.Path(__file__).resolve().parents[1]
BUILD = pathlib.Path(os.environ.get("ROBOTICS1_BOOK_HTML", ROOT / "_build" / "html"))
CHROMIUM = os.environ.get("ROBOTICS1_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
# The flags that work here as root, in a container, with no network; the
# host resolver rule makes any request that escaped the routing fail at once.
CHROMIUM_ARGS = [
    "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--host-resolver-rules=MAP * ~NOTFOUND",
    # The read-only tests share pages kept open in tabs: a tab in the background
    # must not be throttled when a test comes back to it.
    "--disable-background-timer-throttling", "--disable-renderer-backgrounding",
    "--disable-backgrounding-occluded-windows",
]
LOCAL_SCHEMES = ("file:", "data:", "blob:", "about:")
#: the widths every page is checked at: a laptop and a phone
WIDTHS = {"laptop": 1280, "phone": 390}
TIMEOUT_MS = 60_000   # generous: it bounds a failure only (a page is typeset in a few seconds, on a loaded machine too)

#: bytes per page, filled by the page-weight test and printed at the end
WEIGHTS: dict[str, dict[str, int]] = {}


TOC = pathlib.Path(os.environ.get("ROBOTICS1_BOOK_TOC", ROOT / "_toc.yml"))


def toc_files(toc_path: pathlib.Path = TOC) -> list[str]:
    """The documents of the table of contents, in reading order (no suffix)."""
    toc = yaml.safe_load(toc_path.read_text())
    found: list[str] = []

    def walk(node):
        if isinstance(node, dict):
            if "file" in node:
                found.append(str(pathlib.PurePosixPath(node["file"]).with_suffix("")))
            for key in ("parts", "chapters", "sections"):
                for child in node.get(key, []) or []:
                    walk(child)
        elif isinstance(node, list):
            for child in node:
                walk(child)

    found.append(str(pathlib.PurePosixPath(toc["root"]).with_suffix("")))
    walk({k: v for k, v in toc.items() if k != "root"})
    return found


PAGES = toc_files()


def is_chapter(book: pathlib.Path, page_name: str) -> bool:
    """A chapter is a page made from a notebook (its source is an .ipynb)."""
    return (book / "_sources" / f"{page_name}.ipynb").exists()


@dataclasses.dataclass
class Visit:
    """A page opened in the browser and what happened while it loaded."""

    page: object
    opening: dict | None = None                                 # open_by_reader: solutions before/after
    requests: list = dataclasses.field(default_factory=list)   # every URL asked for
    blocked: list = dataclasses.field(default_factory=list)    # non-local URLs (aborted)
    failed: list = dataclasses.field(default_factory=list)     # (URL, reason)
    errors: list = dataclasses.field(default_factory=list)     # console errors, page errors

    def problems(self) -> list[str]:
        return ([f"network request attempted: {u}" for u in self.blocked]
                + [f"request failed: {u} ({why})" for u, why in self.failed]
                + [f"console: {e}" for e in self.errors])


def url_of(book: pathlib.Path, page_name: str, query: str = "") -> str:
    return (book / f"{page_name}.html").as_uri() + query


def local_path(url: str) -> pathlib.Path | None:
    """The file a file:// URL names (query and fragment dropped)."""
    parts = urllib.parse.urlsplit(url)
    if parts.scheme != "file":
        return None
    return pathlib.Path(urllib.parse.unquote(parts.path))


def watch(page) -> Visit:
    visit = Visit(page)

    def route(route):
        url = route.request.url
        if url.startswith(LOCAL_SCHEMES):
            route.continue_()
        else:
            visit.blocked.append(url)
            route.abort("internetdisconnected")

    page.route("**/*", route)
    page.on("request", lambda r: visit.requests.append(r.url))
    page.on("requestfailed", lambda r: None if r.url in visit.blocked
            else visit.failed.append((r.url, r.failure)))
    page.on("console", lambda m: visit.errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: visit.errors.append(f"uncaught {e}"))
    return visit


def settle(page) -> None:
    """Wait until the page is complete: MathJax typeset, fonts and images loaded."""
    page.wait_for_load_state("load")
    page.evaluate("""async () => {
        if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
            await MathJax.startup.promise;
        }
        await document.fonts.ready;
        for (const img of document.images) { img.loading = 'eager'; }
        await Promise.all([...document.images].map(img => img.complete ? null :
            new Promise(done => { img.onload = img.onerror = done; })));
    }""")


def open_page(context, book, page_name, query="", wait=True):
    """A new tab on the page, watched (:func:`watch`); with ``wait``, settled (:func:`settle`) and
    its scrolling boxes marked by _static/book.js."""
    page = context.new_page()
    visit = watch(page)
    page.goto(url_of(book, page_name, query), wait_until="load" if wait else "commit")
    if wait:
        settle(page)
        page.wait_for_function("() => document.documentElement.hasAttribute('data-book-scroll-checked')")
    return visit


# What each solution block of a page shows: its title, how many parts of its body are seen,
# and its toggle's aria-expanded.
SOLUTION_STATE = """() => [...document.querySelectorAll('.bd-article .solution')].map((sol, k) => {
    const seen = el => el.checkVisibility({checkOpacity: true, checkVisibilityCSS: true})
                       && el.getBoundingClientRect().height > 0;
    const title = sol.querySelector(':scope > .admonition-title');
    const body = [...sol.children].filter(c => c !== title);
    const button = title && title.querySelector('.toggle-button');
    return {
        name: sol.id || `solution ${k}`,
        dropdown: sol.classList.contains('dropdown'),
        title: !!title && seen(title),
        body: body.length,
        shown: body.filter(seen).length,
        expanded: button ? button.getAttribute('aria-expanded') : null,
    };
})"""


def finish_transitions(page) -> None:
    """Wait until every finite CSS animation or transition of the page has ended (a toggle's
    content fades in: 0.3 s, longer on a loaded machine)."""
    page.evaluate("""async () => { await Promise.all(document.getAnimations()
        .filter(a => a.effect && a.effect.getComputedTiming().endTime !== Infinity).map(a => a.finished)); }""")


def open_by_reader(visit: Visit) -> None:
    """Open a page's solutions as a reader does, and keep what that showed.

    Each solution's toggle is clicked (a real click); once the fades have ended,
    ``visit.opening`` holds what every solution showed before and after
    (:data:`SOLUTION_STATE`); then everything else is opened and typeset
    (:func:`open_all_solutions`), so the page is fully open.
    """
    page = visit.page
    before = page.evaluate(SOLUTION_STATE)
    solutions = page.locator(".bd-article .solution")
    # from the last to the first: what a click opens (and the formulas MathJax then typesets
    # in it, lazily, as it nears the screen) lies below every toggle still to be clicked, so
    # no toggle moves between being found and being clicked (top-down, a click now and then
    # landed beside a toggle that the content opened above it had just pushed down)
    for k in reversed(range(solutions.count())):
        solutions.nth(k).locator(":scope > .admonition-title .toggle-button").click()
    finish_transitions(page)
    from playwright.sync_api import TimeoutError as PlaywrightTimeout

    try:   # shown at once after the fades; a solution that does not open is reported by the test
        page.wait_for_function(f"() => ({SOLUTION_STATE})().every(s => s.shown === s.body)")
    except PlaywrightTimeout:
        pass
    visit.opening = {"before": before, "after": page.evaluate(SOLUTION_STATE)}
    open_all_solutions(page)
    recheck_scroll(page)
    # back at the top, as loaded: the state is the same whatever the clicks scrolled to (the
    # theme's floating "Back to top" button shows only when scrolled down, over whatever
    # content is under it then)
    page.evaluate("() => window.scrollTo(0, 0)")
    page.wait_for_function("() => window.scrollY === 0")


def recheck_scroll(page) -> None:
    """Have _static/book.js check the scrolling boxes again, as after a resize, and wait until it has."""
    page.evaluate("""() => { document.documentElement.removeAttribute('data-book-scroll-checked');
                             window.dispatchEvent(new Event('resize')); }""")
    page.wait_for_function("() => document.documentElement.hasAttribute('data-book-scroll-checked')")


def open_all_solutions(page) -> None:
    """Open every solution dropdown, toggle and step of the page, as a reader who has tried, and wait
    until their content is fully shown."""
    page.evaluate("""() => {
        document.querySelectorAll('.bd-article .solution.toggle-hidden > .admonition-title .toggle-button, '
                                  + '.bd-article .toggle-hidden > .admonition-title .toggle-button')
            .forEach(b => { if (b.getAttribute('aria-expanded') !== 'true') b.click(); });
        // toggles, the Practice solutions' steps (sphinx-design drop-downs), a new set's answers
        document.querySelectorAll('.bd-article details.toggle-details, .bd-article details.sd-dropdown, '
                                  + '.bd-article details.r1-newset-answers')
            .forEach(d => { d.open = true; });
    }""")
    # a new set's solutions come a step at a time: every "Next step" pressed (the first step is
    # written on the toggle event, which follows the opening)
    page.evaluate("""async () => {
        const sets = [...document.querySelectorAll('.bd-article details.r1-newset-answers')];
        while (!sets.every(d => d.querySelector('.r1-newset-step'))) { await new Promise(r => setTimeout(r, 20)); }
        for (let b; (b = document.querySelector('.bd-article .r1-newset-next'));) { b.click(); }
    }""")
    # the content fades in: until every fade has ended, and all of it is fully shown
    # (while a fade is at opacity 0, its text is not seen)
    finish_transitions(page)
    page.wait_for_function("""() => [...document.querySelectorAll('.bd-article .solution, .bd-article .dropdown')]
        .every(sol => [...sol.children].filter(c => !c.classList.contains('admonition-title'))
                     .every(c => getComputedStyle(c).opacity === '1' && getComputedStyle(c).visibility !== 'hidden'))""")
    typeset_all(page)


def typeset_all(page) -> None:
    """Typeset every formula of the page now (MathJax typesets lazily, ui/lazy: a formula
    when it nears the screen), then wait until _static/book.js has marked the wide ones
    that scroll."""
    page.evaluate("""async () => {
        const doc = window.MathJax && MathJax.startup && MathJax.startup.document;
        if (doc && doc.lazyTypesetAll) { await doc.lazyTypesetAll(); }
    }""")
    page.wait_for_function("() => !document.querySelector('.bd-article mjx-lazy')")
    page.wait_for_function("() => document.documentElement.hasAttribute('data-book-scroll-checked')")
