"""Measure what a reader's browser does with each page of the built book (a benchmark, never a test).

    .venv/bin/python -m tools.bench_pages [--loads N] [HTML_ROOT]

For every page of ``_toc.yml``, opened from disk (file://) in headless Chromium
(Debian's) with the network blocked, N times (default 5), each time in a fresh
browser context (nothing cached):

- the first contentful paint and the load event, in seconds after the navigation
  started (median of the N loads; issue 21's targets are 0.3 s and 0.8 s on every page);
- the moment MathJax has typeset the page (median), for information;
- the weight: the bytes on disk of every file the browser read to show the
  page, shared theme/MathJax/fonts included (the budget is 3 MB), and the
  page's own part (its HTML with the embedded animation frames, its images).

Prints a table and writes .bench/pages.json (flat {"label [unit]": number}),
which tools/bench.py collects with the other benchmarks. Needs a built book
(``./run build``).
"""

from __future__ import annotations

import json
import pathlib
import statistics
import sys
import urllib.parse

ROOT = pathlib.Path(__file__).resolve().parent.parent

from tools.book_pages import CHROMIUM, CHROMIUM_ARGS, LOCAL_SCHEMES, PAGES  # noqa: E402


def local_file(url: str) -> pathlib.Path | None:
    parts = urllib.parse.urlsplit(url)
    if parts.scheme != "file":
        return None
    p = pathlib.Path(urllib.parse.unquote(parts.path))
    return p if p.is_file() else None


def measure(browser, html_root: pathlib.Path, name: str) -> dict:
    ctx = browser.new_context(offline=True, service_workers="block", viewport={"width": 1280, "height": 900})
    page = ctx.new_page()
    requested: list[str] = []
    page.route("**/*", lambda r: r.continue_() if r.request.url.startswith(LOCAL_SCHEMES) else r.abort())
    page.on("request", lambda r: requested.append(r.url))
    page.goto((html_root / f"{name}.html").as_uri(), wait_until="load")
    times = page.evaluate("""async () => {
        const nav = performance.getEntriesByType('navigation')[0];
        // the paint entry may come after the load event on a light page: wait for it
        const fcp = await new Promise(done => new PerformanceObserver(list => {
            for (const e of list.getEntries()) { if (e.name === 'first-contentful-paint') done(e); }
        }).observe({type: 'paint', buffered: true}));
        let typeset = null;
        if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
            await MathJax.startup.promise;
            typeset = performance.now();
        }
        await document.fonts.ready;
        return {load: nav.loadEventStart, typeset, fcp: fcp.startTime};
    }""")
    files = {p.resolve() for p in map(local_file, requested) if p is not None}
    static = (html_root / "_static").resolve()
    total = sum(p.stat().st_size for p in files)
    own = sum(p.stat().st_size for p in files if static not in p.parents)
    ctx.close()
    return {"load": times["load"] / 1000, "fcp": times["fcp"] / 1000, "typeset": (times["typeset"] or 0) / 1000,
            "total": total, "own": own}


def main(argv: list[str]) -> int:
    loads = 5
    if "--loads" in argv:
        k = argv.index("--loads")
        loads = int(argv[k + 1])
        del argv[k:k + 2]
    html_root = pathlib.Path(argv[0] if argv else ROOT / "_build" / "html").resolve()
    if not (html_root / "index.html").is_file():
        print(f"bench_pages: expected a built book in {html_root} (./run build), got no index.html", file=sys.stderr)
        return 1
    from playwright.sync_api import sync_playwright

    results: dict[str, float] = {}
    print(f"{'page':<18} {'FCP [s]':>8} {'load [s]':>9} {'typeset [s]':>12} {'all [MB]':>9} {'own [MB]':>9}   (median of {loads} loads)")
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True)
        try:
            for name in PAGES:
                runs = [measure(browser, html_root, name) for _ in range(loads)]
                load = statistics.median(r["load"] for r in runs)
                fcp = statistics.median(r["fcp"] for r in runs)
                typeset = statistics.median(r["typeset"] for r in runs)
                total, own = runs[-1]["total"], runs[-1]["own"]
                print(f"{name:<18} {fcp:>8.3f} {load:>9.3f} {typeset:>12.3f} {total / 1e6:>9.2f} {own / 1e6:>9.2f}")
                results[f"{name} first contentful paint, median of {loads} [s]"] = round(fcp, 4)
                results[f"{name} load event, median of {loads} [s]"] = round(load, 4)
                results[f"{name} typeset, median of {loads} [s]"] = round(typeset, 4)
                results[f"{name} weight, all files read [MB]"] = round(total / 1e6, 3)
                results[f"{name} weight, own (html, images) [MB]"] = round(own / 1e6, 3)
        finally:
            browser.close()
    out = ROOT / ".bench" / "pages.json"
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(results, indent=1) + "\n")
    print(f"written: {out.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
