"""Measure the live Play widgets in the browser: redraw time per slider move, page weight.

    .venv/bin/python -m tools.bench_live [--moves N]     # needs a built book (./run build)

For each chapter's widget, in headless Chromium on the built book (opened
from disk, network blocked): N slider moves (default 200, each a random
control set to a random step, as a reader drags), each timed from the
``input`` event to the end of the forced style and layout of the page (the
widget's work: the generated functions, the text, the SVG). Reports the
median and the 95th percentile [ms], and the bytes the chapter page loads
(every file it requests: page, images, scripts, styles, fonts) [MB].
Writes ``.bench/live.json`` (flat ``{"label [unit]": number}``), which
``tools/bench.py`` prints with the other benchmarks. A benchmark, never a test.
"""

from __future__ import annotations

import json
import pathlib
import statistics
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent

from tools.book_pages import BUILD, CHROMIUM, CHROMIUM_ARGS, local_path, open_page  # noqa: E402

MOVE = """([w, n, seed]) => {
    const widget = window.R1Live.widgets[w];
    const keys = Object.keys(widget.controls);
    let s = seed;
    const rand = () => { s = (s * 1103515245 + 12345) % 2147483648; return s / 2147483648; };
    const root = document.querySelector(`.r1-live[data-widget="${w}"]`);
    const times = [];
    for (let k = 0; k < n; k++) {
        const c = widget.controls[keys[Math.floor(rand() * keys.length)]].input;
        if (c.tagName === "SELECT") { c.selectedIndex = Math.floor(rand() * c.options.length); }
        else {
            const steps = Math.round((+c.max - +c.min) / +c.step);
            c.value = String(+c.min + Math.floor(rand() * (steps + 1)) * +c.step);
        }
        const t0 = performance.now();
        c.dispatchEvent(new Event("input", { bubbles: true }));
        void root.getBoundingClientRect(); void document.body.offsetHeight;   // style + layout now
        times.push(performance.now() - t0);
    }
    return times;
}"""


def main(argv: list[str]) -> int:
    moves = int(argv[argv.index("--moves") + 1]) if "--moves" in argv else 200
    if not (BUILD / "index.html").exists():
        print(f"Expected a built book in {BUILD} (run ./run build), got no index.html.", file=sys.stderr)
        return 1
    from playwright.sync_api import sync_playwright

    results: dict[str, float] = {}
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True)
        ctx = browser.new_context(offline=True, service_workers="block", viewport={"width": 1280, "height": 900})
        for n in range(1, 6):
            name, widget = f"book/exercise{n}", f"ex{n}"
            if not (BUILD / f"{name}.html").exists():
                continue
            visit = open_page(ctx, BUILD, name)
            if not visit.page.evaluate("(w) => !!(window.R1Live && window.R1Live.widgets[w])", widget):
                print(f"{name}: no live widget", file=sys.stderr)
                visit.page.close()
                continue
            visit.page.evaluate(MOVE, [widget, 20, 1])           # warm-up (JIT)
            times = sorted(visit.page.evaluate(MOVE, [widget, moves, 7 + n]))
            files = {local_path(u) for u in visit.requests}
            weight = sum(f.stat().st_size for f in files if f is not None and f.is_file())
            results[f"live {widget} redraw median [ms]"] = round(statistics.median(times), 2)
            results[f"live {widget} redraw p95 [ms]"] = round(times[int(0.95 * (len(times) - 1))], 2)
            results[f"page {name}.html, all files loaded [MB]"] = round(weight / 1e6, 2)
            visit.page.close()
        ctx.close()
        browser.close()
    gen = BUILD / "_static" / "play" / "generated" / "robotics1.js"
    runtime = [BUILD / "_static" / "play" / f for f in ("live.js", "live.css")]
    if gen.exists():
        results["live scripts: generated + runtime [kB]"] = round(
            (gen.stat().st_size + sum(f.stat().st_size for f in runtime if f.exists())) / 1e3, 1)
    width = max(len(k) for k in results)
    for k, v in results.items():
        print(f"{k:<{width}}  {v}")
    out = ROOT / ".bench"
    out.mkdir(exist_ok=True)
    (out / "live.json").write_text(json.dumps(results, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
