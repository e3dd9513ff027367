"""Screenshots of every page of the built book, for a person to look at.

    ./run shots            # (builds nothing: run ./run build first)

For every page of ``_toc.yml``, at 1280 px (a laptop) and 390 px (a phone),
with the solutions closed (as a reader arrives) and open (every solution
and folded block opened): a full-page PNG in _build/shots/, named
``<page>-<width>-<closed|open>.png`` (``book/exercise1`` -> ``exercise1``).
The book is opened from disk with the network blocked, as in the browser tests.
"""

from __future__ import annotations

import os
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent

from tools.book_pages import CHROMIUM, CHROMIUM_ARGS, LOCAL_SCHEMES, PAGES, open_all_solutions, settle  # noqa: E402

# SHOTS_WIDTHS=390 ./run shots: one width only; SHOTS_PAGES=book/exercise4,book/intro: those pages
ONLY = [p for p in os.environ.get("SHOTS_PAGES", "").split(",") if p]
WIDTHS = tuple(int(w) for w in os.environ.get("SHOTS_WIDTHS", "1280,390").split(","))


def main(argv: list[str]) -> int:
    html_root = pathlib.Path(argv[0] if argv else ROOT / "_build" / "html").resolve()
    if not (html_root / "index.html").is_file():
        print(f"shots: expected a built book in {html_root} (./run build), got no index.html", file=sys.stderr)
        return 1
    out = ROOT / "_build" / "shots"
    out.mkdir(parents=True, exist_ok=True)
    from playwright.sync_api import sync_playwright

    failed: list[str] = []
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True)
        try:
            for width in WIDTHS:
                ctx = browser.new_context(offline=True, service_workers="block",
                                          viewport={"width": width, "height": 900})
                for name in [p for p in PAGES if not ONLY or p in ONLY]:
                    page = ctx.new_page()
                    page.route("**/*", lambda r: r.continue_() if r.request.url.startswith(LOCAL_SCHEMES)
                               else r.abort())
                    page.goto((html_root / f"{name}.html").as_uri(), wait_until="load")
                    settle(page)
                    stem = pathlib.PurePosixPath(name).name
                    for state in ("closed", "open"):
                        if state == "open":
                            # every solution open and faded in, every formula typeset (lazy MathJax)
                            open_all_solutions(page)
                        path = out / f"{stem}-{width}-{state}.png"
                        try:   # a long page on a busy machine takes a while
                            page.screenshot(path=str(path), full_page=True, timeout=180_000)
                        except Exception as exc:   # noqa: BLE001 - reported, the other shots go on
                            failed.append(f"{path.name}: {exc}".splitlines()[0])
                            continue
                        print(f"shots: {path.relative_to(ROOT)}")
                    page.close()
                ctx.close()
        finally:
            browser.close()
    for line in failed:
        print(f"shots: FAILED {line}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
