"""Measure the JupyterLab tests: slider-to-redraw time per widget, and the test's wall time.

    .venv/bin/python -m tools.bench_lab     # (./run bench runs every tools/bench_*.py)

Runs ``pytest tests/lab`` once (JupyterLab on a free port, Debian's chromium,
every chapter run in its own kernel at once, each widget's first slider moved
ten times with the keyboard) and writes .bench/lab.json, flat
{"label [unit]": number}:

* ``lab redraw exerciseN [ms]``: median over the ten moves of the time from
  the keydown to the redrawn output on screen (kernel idle after the change,
  the widget's image replaced and decoded, or its printed text changed, and
  one frame painted); the target is 150 ms;
* ``lab kernel idle exerciseN [ms]``: the part of it until the kernel went
  idle after the change (the callback ran and its output was sent); the
  rest is the page's (receiving, decoding, painting);
* ``lab server start [s]``, ``lab JupyterLab loaded [s]``,
  ``lab run all chapters [s]``: the phases of the test session;
* ``lab tests wall [s]``: the whole pytest run, start to exit.

A benchmark, not a test: nothing here asserts a time. The exit code is
pytest's, so a failing lab test is not reported as a measurement.
"""

from __future__ import annotations

import json
import os
import pathlib
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / ".bench" / "lab.json"


def main(argv: list[str]) -> int:
    OUT.parent.mkdir(exist_ok=True)
    OUT.unlink(missing_ok=True)
    env = dict(os.environ, ROBOTICS1_LAB_BENCH=str(OUT))
    start = time.perf_counter()
    code = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "tests/lab", *argv],
                          cwd=ROOT, env=env).returncode
    wall = time.perf_counter() - start
    data = json.loads(OUT.read_text()) if OUT.exists() else {}
    data["lab tests wall [s]"] = round(wall, 2)
    OUT.write_text(json.dumps(data, indent=1) + "\n")
    for label, value in data.items():
        print(f"{label:<34} {value:>9}")
    return code


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
