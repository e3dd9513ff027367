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

from book_pages import BUILD, CHROMIUM, CHROMIUM_ARGS, PAGES, TIMEOUT_MS, WEIGHTS, Visit, open_page


def pytest_generate_tests(metafunc):
    if "page_name" in metafunc.fixturenames:
        metafunc.parametrize("page_name", PAGES)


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
def context(browser):
    ctx = browser.new_context(offline=True, service_workers="block",
                              viewport={"width": 1280, "height": 900})
    ctx.set_default_timeout(TIMEOUT_MS)
    yield ctx
    ctx.close()


@pytest.fixture(scope="session")
def visits(context, book):
    """Pages opened once and shared by the read-only tests (nothing is clicked)."""
    cache: dict[str, Visit] = {}

    def get(page_name: str) -> Visit:
        if page_name not in cache:
            cache[page_name] = open_page(context, book, page_name)
        cache[page_name].page.bring_to_front()
        return cache[page_name]

    yield get
    for visit in cache.values():
        visit.page.close()


@pytest.fixture
def fresh(context, book):
    """A page opened just for this test (for tests that click)."""
    opened: list[Visit] = []

    def get(page_name: str, query: str = "", wait: bool = True) -> Visit:
        visit = open_page(context, book, page_name, query, wait)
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
