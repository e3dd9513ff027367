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

ROOT = pathlib.Path(__file__).resolve().parents[2]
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
TIMEOUT_MS = 20_000   # generous: a page is typeset in about a second here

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
    page = context.new_page()
    visit = watch(page)
    page.goto(url_of(book, page_name, query), wait_until="load" if wait else "commit")
    if wait:
        settle(page)
    return visit


def open_all_solutions(page) -> None:
    """Open every solution dropdown and toggle of the page, as a reader who has tried, and wait
    until their content is fully shown."""
    page.evaluate("""() => {
        document.querySelectorAll('.bd-article .solution.toggle-hidden > .admonition-title .toggle-button, '
                                  + '.bd-article .toggle-hidden > .admonition-title .toggle-button')
            .forEach(b => { if (b.getAttribute('aria-expanded') !== 'true') b.click(); });
        document.querySelectorAll('.bd-article details.toggle-details').forEach(d => { d.open = true; });
    }""")
    # the content fades in (a 0.3 s CSS transition, longer on a loaded machine): until every
    # finite CSS animation has ended, and all of it is fully shown
    # (while a fade is at opacity 0, its text is not seen)
    page.evaluate("""async () => { await Promise.all(document.getAnimations()
        .filter(a => a.effect && a.effect.getComputedTiming().endTime !== Infinity).map(a => a.finished)); }""")
    page.wait_for_function("""() => [...document.querySelectorAll('.bd-article .solution, .bd-article .dropdown')]
        .every(sol => [...sol.children].filter(c => !c.classList.contains('admonition-title'))
                     .every(c => getComputedStyle(c).opacity === '1' && getComputedStyle(c).visibility !== 'hidden'))""",
                           timeout=15_000)
    typeset_all(page)


def typeset_all(page) -> None:
    """Typeset every formula of the page now (MathJax typesets lazily, ui/lazy: a formula
    when it nears the screen), then wait until _static/book.js has marked the wide ones
    that scroll."""
    page.evaluate("""async () => {
        const doc = window.MathJax && MathJax.startup && MathJax.startup.document;
        if (doc && doc.lazyTypesetAll) { await doc.lazyTypesetAll(); }
    }""")
    page.wait_for_function("() => !document.querySelector('.bd-article mjx-lazy')", timeout=15_000)
    page.wait_for_function("() => document.documentElement.hasAttribute('data-book-scroll-checked')",
                           timeout=15_000)
