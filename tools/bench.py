"""Measure what the closing notes report: times and page sizes (a benchmark, never a test).

    ./run bench              # everything below
    ./run bench --no-suite   # skip timing the full `./run test` (it takes the longest)

Reports: the full test command; the book build; each notebook's execution
(on a copy, outputs untouched); the bare floor (a kernel start plus importing
numpy, sympy and matplotlib); the size of each built page with the images it
loads. Results also go to .bench/results.json.
"""

from __future__ import annotations

import json
import pathlib
import re
import subprocess
import sys
import time

import nbformat
from nbclient import NotebookClient

ROOT = pathlib.Path(__file__).resolve().parent.parent


def timed(cmd: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run(cmd, cwd=ROOT, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def execute(nb) -> float:
    client = NotebookClient(nb, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(ROOT / "book")}}, record_timing=False)
    start = time.perf_counter()
    client.execute()  # on the in-memory copy: the file on disk is not touched
    return time.perf_counter() - start


def floor() -> float:
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(
        "import numpy, sympy, matplotlib.pyplot")])
    return execute(nb)


def page_sizes(html_root: pathlib.Path) -> dict[str, int]:
    sizes = {}
    for page in sorted(html_root.rglob("*.html")):
        text = page.read_text(errors="replace")
        total = page.stat().st_size
        for src in set(re.findall(r'src="([^"]+\.(?:png|jpg|jpeg|svg|gif))"', text)):
            f = (page.parent / src).resolve()
            if f.exists():
                total += f.stat().st_size
        sizes[str(page.relative_to(html_root))] = total
    return sizes


def main(argv: list[str]) -> int:
    results: dict[str, object] = {}
    if "--no-suite" not in argv:
        results["test command [s]"] = round(timed(["./run", "test"]), 1)
    results["book build [s]"] = round(timed(["./run", "build"]), 1)
    results["bare floor: kernel + numpy, sympy, matplotlib [s]"] = round(floor(), 2)
    for path in sorted((ROOT / "book").glob("*.ipynb")):
        results[f"execute {path.name} [s]"] = round(execute(nbformat.read(path, as_version=4)), 2)
    sizes = page_sizes(ROOT / "_build" / "html")
    for name in ("book/intro.html",) + tuple(f"book/{p.stem}.html" for p in sorted((ROOT / "book").glob("*.ipynb"))):
        if name in sizes:
            results[f"page {name} with images [MB]"] = round(sizes[name] / 1e6, 2)
    width = max(len(k) for k in results)
    for k, v in results.items():
        print(f"{k:<{width}}  {v}")
    out = ROOT / ".bench"
    out.mkdir(exist_ok=True)
    (out / "results.json").write_text(json.dumps(results, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
