"""Browser tests of the built book: headless Chromium (Debian's), network blocked.

The book under test is the build in ``_build/html`` (``./run build``), or the
folder named by ``ROBOTICS1_BOOK_HTML`` (with its table of contents in
``ROBOTICS1_BOOK_TOC``, default ``_toc.yml``). It is first copied to a temporary
folder, as a reader would copy it to a USB stick, and every page is opened
from there through ``file://``: nothing may come from anywhere else. Every
request that is not ``file:``/``data:``/``blob:`` is aborted and recorded, and
a test that saw one fails.

The pages are those of ``_toc.yml`` (root first, then every ``file`` in
order), so a chapter the table of contents gains is covered with no change
here.
"""

from __future__ import annotations

import pathlib
import shutil

import pytest

from tools.book_pages import (BUILD, CHROMIUM, CHROMIUM_ARGS, PAGES, TIMEOUT_MS, WEIGHTS, WIDTHS, Visit, open_page,
                        open_by_reader)

#: the parameters that name the page a test reads (the Play widgets name their chapter)
PAGE_PARAMS = ("page_name", "name", "practice_page")


def pytest_generate_tests(metafunc):
    if "page_name" in metafunc.fixturenames:
        metafunc.parametrize("page_name", PAGES)


def page_of(item) -> str | None:
    params = getattr(getattr(item, "callspec", None), "params", {})
    for key in PAGE_PARAMS:
        if isinstance(params.get(key), str):
            return params[key]
    if isinstance(params.get("widget"), str):
        return f"book/exercise{params['widget'][2:]}"
    return None


#: the groups that take longest, handed out first (``--no-loadscope-reorder``: in this order,
#: then as collected): the PDF (printed once), the API page (the most elements: axe-core's
#: colour-contrast rule alone takes half a minute on it at each width)
FIRST_GROUPS = ("pdf", "book/api", "book/api|phone")


def group_of(item) -> str | None:
    if item.path.name == "test_pdf.py":
        return "pdf"
    if item.path.name == "test_paper_pdf.py":
        return "paper"        # the exam paper and its key: printed once, on one worker
    name = page_of(item)
    if name is None:
        return None
    width = getattr(getattr(item, "callspec", None), "params", {}).get("label", "laptop")
    return name if width == "laptop" else f"{name}|{width}"


def pytest_collection_modifyitems(config, items):
    """Each test runs on the worker that has its page at its width (``--dist loadgroup``): one
    group per page and width, so that every file's tests of that page share its loads
    (``pages``); the PDF is a group of its own; the longest groups are scheduled first
    (FIRST_GROUPS); a test of no page goes where there is room."""
    for item in items:
        if (group := group_of(item)) is not None:
            item.add_marker(pytest.mark.xdist_group(group))
    rank = {g: k for k, g in enumerate(FIRST_GROUPS)}
    items.sort(key=lambda item: rank.get(group_of(item), len(rank)))   # stable: the rest keep their order


@pytest.fixture(scope="session")
def book(tmp_path_factory) -> pathlib.Path:
    """A copy of the built book in a fresh folder (the 'USB stick')."""
    if not (BUILD / "index.html").exists():
        pytest.fail(f"Expected a built book in {BUILD} (run ./run build), got no index.html.")
    # a folder name with a space and a non-ASCII letter, as a reader's may have
    dest = tmp_path_factory.mktemp("usb-stick") / "Robotics 1 — the book"
    shutil.copytree(BUILD, dest, symlinks=True)
    return dest


@pytest.fixture(scope="session")
def browser():
    from playwright.sync_api import sync_playwright

    if not pathlib.Path(CHROMIUM).exists():
        pytest.fail(f"Expected Debian's chromium at {CHROMIUM} (./run test installs it), got nothing.")
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True)
        yield browser
        browser.close()


@pytest.fixture(scope="session")
def contexts(browser):
    """One browser context per width (WIDTHS: "laptop" 1280 px, "phone" 390 px)."""
    made = {}
    for label, width in WIDTHS.items():
        ctx = browser.new_context(offline=True, service_workers="block",
                                  viewport={"width": width, "height": 900})
        ctx.set_default_timeout(TIMEOUT_MS)
        made[label] = ctx
    yield made
    for ctx in made.values():
        ctx.close()


@pytest.fixture(scope="session")
def context(contexts):
    """The laptop's context (1280 px)."""
    return contexts["laptop"]


@pytest.fixture(scope="session")
def pages(contexts, book):
    """pages(name, width="laptop", state="closed") -> the page loaded ONCE per page, width and
    state in this session, and shared by every test (of every file) that reads it:

    - ``"closed"``: as loaded, every solution closed. Tests read it; nothing on it is clicked.
    - ``"open"``: loaded apart, then opened as a reader does (:func:`book_pages.open_by_reader`:
      each solution's toggle clicked, the rest opened, every formula typeset); what each
      solution showed before and after its click is kept in ``visit.opening``.

    A test that clicks anything else opens a page of its own (``fresh``/``clicked``).
    """
    cache: dict[tuple[str, str, str], Visit] = {}

    def get(page_name: str, width: str = "laptop", state: str = "closed") -> Visit:
        key = (page_name, width, state)
        if key not in cache:
            if state not in ("closed", "open"):
                raise ValueError(f"Expected state 'closed' or 'open', got {state!r}.")
            visit = open_page(contexts[width], book, page_name)
            if state == "open":
                open_by_reader(visit)
            cache[key] = visit
        cache[key].page.bring_to_front()
        return cache[key]

    yield get
    for visit in cache.values():
        visit.page.close()


@pytest.fixture(scope="session")
def visits(pages):
    """visits(name): the page at 1280 px with its solutions closed (``pages(name)``)."""
    return pages


@pytest.fixture
def fresh(contexts, book):
    """fresh(name, query="", wait=True, width="laptop"): a page opened just for this test (it clicks)."""
    opened: list[Visit] = []

    def get(page_name: str, query: str = "", wait: bool = True, width: str = "laptop") -> Visit:
        visit = open_page(contexts[width], book, page_name, query, wait)
        opened.append(visit)
        return visit

    yield get
    for visit in opened:
        visit.page.close()


@pytest.hookimpl(wrapper=True)
def pytest_runtest_makereport(item, call):
    """Carry the page weights a test measured in its report (pytest-xdist: to the controller)."""
    report = yield
    if call.when == "call":
        page_name = getattr(item, "callspec", None) and item.callspec.params.get("page_name")
        if page_name in WEIGHTS:
            report.user_properties.append(("page weight", (page_name, WEIGHTS[page_name])))
    return report


def pytest_runtest_logreport(report):
    for key, value in report.user_properties:
        if key == "page weight":
            page_name, weight = value
            WEIGHTS[page_name] = dict(weight)


def pytest_terminal_summary(terminalreporter):
    if not WEIGHTS:
        return
    tr = terminalreporter
    tr.section("page weight (bytes read from disk to show each page)")
    width = max(len(name) for name in WEIGHTS)
    tr.write_line(f"{'page':<{width}}  {'page+images+animations':>22}  {'with shared css/js/fonts':>24}")
    for name, w in sorted(WEIGHTS.items(), key=lambda kv: PAGES.index(kv[0]) if kv[0] in PAGES else len(PAGES)):
        tr.write_line(f"{name:<{width}}  {w['own'] / 1e6:>19.2f} MB  {w['total'] / 1e6:>21.2f} MB")
