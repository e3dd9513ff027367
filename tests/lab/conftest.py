"""JupyterLab tests: one server, one browser, every chapter run once and shared.

The session starts the project's JupyterLab on a temporary copy of book/
(:func:`lab.serve`), opens it in Debian's chromium (headless), opens every
chapter and runs all their cells at once (one kernel each, as a user with a
tab per chapter would), and hands each test the report of what the page then
shows. Nothing is left running: the browser closes and the server's whole
family of processes ends when the session does.

``ROBOTICS1_LAB_BENCH=path.json`` also writes the redraw medians there
(``tools/bench_lab.py`` sets it).
"""

from __future__ import annotations

import pathlib
import time

import pytest

import lab
from lab import REDRAWS, TIMES


def pytest_generate_tests(metafunc):
    if "chapter" in metafunc.fixturenames:
        metafunc.parametrize("chapter", lab.CHAPTERS)


def _snapshot(folder: pathlib.Path) -> dict:
    """Every file and folder of book/ with its mtime, but the Practice part that the book
    build (running beside these tests in ./run test) generates."""
    paths = []
    for top in sorted(folder.iterdir()):
        if top.name != lab.GENERATED:
            paths += [top, *sorted(top.rglob("*"))] if top.is_dir() else [top]
    return {str(p.relative_to(folder)): p.stat().st_mtime_ns for p in paths}


@pytest.fixture(scope="session")
def server():
    before = _snapshot(lab.BOOK)
    start = time.perf_counter()
    with lab.serve() as running:
        TIMES["server start [s]"] = time.perf_counter() - start
        yield running
    after = _snapshot(lab.BOOK)
    changed = sorted(set(before.items()) ^ set(after.items()))
    assert not changed, f"the JupyterLab tests wrote into book/: {changed[:5]}"


@pytest.fixture(scope="session")
def page(server):
    from playwright.sync_api import sync_playwright

    if not pathlib.Path(lab.CHROMIUM).exists():
        pytest.fail(f"Expected Debian's chromium at {lab.CHROMIUM} (./run test installs it), got nothing.")
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=lab.CHROMIUM, args=lab.CHROMIUM_ARGS, headless=True)
        try:
            context = browser.new_context(viewport={"width": 1400, "height": 1000}, service_workers="block")
            context.set_default_timeout(lab.TIMEOUT_MS)
            page = context.new_page()
            page.blocked = lab.allow_only(page, server)
            page.page_errors = []
            page.on("pageerror", lambda e: page.page_errors.append(str(e)))
            start = time.perf_counter()
            lab.open_lab(page, server)
            TIMES["JupyterLab loaded [s]"] = time.perf_counter() - start
            yield page
        finally:
            browser.close()


@pytest.fixture(scope="session")
def runs(page):
    """{chapter: {ok, seconds}}: every chapter run to the end, all at once."""
    start = time.perf_counter()
    result = page.evaluate(lab.RUN_ALL_JS, lab.CHAPTERS)
    TIMES["run all chapters [s]"] = time.perf_counter() - start
    return result


@pytest.fixture(scope="session")
def reports(page, runs):
    cache: dict[str, dict] = {}

    def get(chapter: str) -> dict:
        if chapter not in cache:
            cache[chapter] = page.evaluate(lab.REPORT_JS, {"path": chapter, "timeoutMs": lab.TIMEOUT_MS,
                                                           "runTimeoutMs": lab.RUN_TIMEOUT_MS})
        return cache[chapter]

    return get


def pytest_terminal_summary(terminalreporter):
    lines = lab.summary(REDRAWS, TIMES)
    if lines:
        terminalreporter.section("JupyterLab: redraw after a slider move (median of the moves), times")
        for line in lines:
            terminalreporter.write_line(line)
    lab.write_bench(REDRAWS, TIMES)
