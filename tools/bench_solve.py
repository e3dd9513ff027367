"""Measure ./run solve, ./run variant and ./run pdf, and the practice pages' sizes (a benchmark, not a test).

    .venv/bin/python -m tools.bench_solve [--no-pdf]

Writes .bench/solve.json, flat {"label [unit]": number}: the wall time of
each `./run solve EXERCISE --exam` as a process (Python start and imports
included) and of `robotics1.exam.solve` in-process (median of 5), of
`./run variant --seed N` for the practice seeds, of `./run pdf` on the built
book (with its page count and size), and the bytes of each built practice
page with the figures it loads. Reads _build/html (./run build first).
"""

from __future__ import annotations

import json
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]


def wall(cmd) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, cwd=ROOT, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main(argv) -> int:
    from robotics1 import exam
    from robotics1 import variants as variant

    py = sys.executable
    out = {}
    for ex in exam.KEYS:
        args = ["--exam", "r_d1"] if ex == "ex5" else ["--exam"]
        out[f"solve {ex}, process [s]"] = round(wall([py, "-m", "robotics1", "solve", ex, *args, "--json"]), 3)
        data = exam.exam_data(ex, "r_d1" if ex == "ex5" else None)
        times = []
        for _ in range(5):
            t0 = time.perf_counter()
            exam.solve(ex, data)
            times.append(time.perf_counter() - t0)
        out[f"solve {ex}, in-process median [ms]"] = round(1e3 * statistics.median(times), 2)
    with tempfile.TemporaryDirectory() as tmp:
        for seed in variant.PRACTICE_SEEDS:
            out[f"variant --seed {seed} [s]"] = round(
                wall([py, "-m", "robotics1", "variant", "--seed", str(seed), "--out", f"{tmp}/seed-{seed}"]), 2)
        if "--no-pdf" not in argv:
            pdf = pathlib.Path(tmp) / "exam.pdf"
            html = ROOT / "_build" / "html"
            out["pdf [s]"] = round(wall([py, "-m", "tools.pdf", "--html", str(html), "--out", str(pdf)]), 1)
            from pypdf import PdfReader

            out["pdf pages"] = len(PdfReader(pdf).pages)
            out["pdf [MB]"] = round(pdf.stat().st_size / 1e6, 2)
    for page in sorted((ROOT / "_build" / "html" / "book" / "practice").glob("*.html")):
        text = page.read_text(errors="replace")
        total = page.stat().st_size + sum((page.parent / src).stat().st_size
                                          for src in set(re.findall(r'src="([^"]+\.png)"', text))
                                          if (page.parent / src).exists())
        out[f"practice {page.stem} page + images [MB]"] = round(total / 1e6, 3)
    (ROOT / ".bench").mkdir(exist_ok=True)
    (ROOT / ".bench" / "solve.json").write_text(json.dumps(out, indent=1) + "\n")
    for k, v in out.items():
        print(f"{k:<45s} {v}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
