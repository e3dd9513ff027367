"""Measure what the closing notes report: times and page sizes (a benchmark, never a test).

    ./run bench                 # everything below but the clean-clone CI run
    ./run bench --clean-clone   # also `CI=true bash .ci/run` on a clean clone
    ./run bench --no-suite      # skip the whole `./run test` (the per-part times stay)
    ./run bench --only-others   # just run the other tools/bench_*.py and print every result

Reports, each as wall time and CPU time (user + system of every process the
step ran: on a machine shared with other work the wall time varies with the
load, the CPU time much less):

* each part of `./run test` alone, warm (unit, nbval, perturbed, book,
  browser, lab), and `./run test` as a whole (its parts overlap on the cores);
* `./run build` on a fresh clone (no .venv, no node_modules: the venv with
  uv, npm ci, the build); with --clean-clone, `.ci/run` on a clean clone;
* each notebook's execution (on a copy, outputs untouched) and the bare
  floor (a kernel start plus importing numpy, sympy and matplotlib);
* the size of each built page with the images it loads.

Results go to .bench/bench.json (flat {"label [unit]": number}). Then every
other tools/bench_*.py is run (each writes its own .bench/<name>.json), and
every .bench/*.json is printed. Load average and core count are recorded so
that numbers from a busy machine are read as such.
"""

from __future__ import annotations

import json
import os
import pathlib
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

import nbformat
from nbclient import NotebookClient

ROOT = pathlib.Path(__file__).resolve().parent.parent
BENCH = ROOT / ".bench"
PARTS = ("unit", "quick", "nbval", "perturbed", "book", "browser", "lab")


def cpu_of_children() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def timed(cmd: list[str], cwd: pathlib.Path = ROOT, env: dict | None = None) -> tuple[float, float]:
    """(wall s, CPU s) of a command run to completion; its output goes to .bench/logs/."""
    logs = BENCH / "logs"
    logs.mkdir(parents=True, exist_ok=True)
    name = re.sub(r"[^\w.-]+", "_", " ".join(cmd))[-80:]
    cpu0, start = cpu_of_children(), time.perf_counter()
    with open(logs / f"{name}.log", "w") as out:
        proc = subprocess.run(cmd, cwd=cwd, env=env, stdout=out, stderr=subprocess.STDOUT)
    wall, cpu = time.perf_counter() - start, cpu_of_children() - cpu0
    if proc.returncode != 0:
        raise SystemExit(f"bench: {' '.join(cmd)} failed (exit {proc.returncode}), see {logs / (name + '.log')}")
    return round(wall, 1), round(cpu, 1)


def fresh_clone() -> pathlib.Path:
    """A clone of this checkout's HEAD in a temporary folder: no .venv, no node_modules."""
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="robotics1-bench-"))
    subprocess.run(["git", "clone", "--quiet", str(ROOT), str(tmp / "book")], check=True)
    return tmp / "book"


def execute(nb) -> tuple[float, float]:
    """(wall s, the kernel's CPU s) of running a notebook top to bottom."""
    nb.cells.append(nbformat.v4.new_code_cell("import time as _t; print(_t.process_time())"))
    client = NotebookClient(nb, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(ROOT / "book")}}, record_timing=False)
    start = time.perf_counter()
    client.execute()  # on the in-memory copy: the file on disk is not touched
    wall = time.perf_counter() - start
    return round(wall, 2), round(float(nb.cells[-1].outputs[0]["text"]), 2)


def floor() -> tuple[float, float]:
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


def record(results: dict, label: str, wall_cpu: tuple[float, float]) -> None:
    """Store (and show) a step's wall and CPU seconds (a notebook's: its kernel's CPU)."""
    results[f"{label}, wall [s]"], results[f"{label}, CPU [s]"] = wall_cpu
    print(f"bench: {label}: {wall_cpu[0]} s wall, {wall_cpu[1]} s CPU", flush=True)


def own_benchmarks(argv: list[str]) -> dict:
    results: dict[str, float] = {"cores": os.cpu_count() or 0,
                                 "load average at start (1 min)": round(os.getloadavg()[0], 1)}
    run = str(ROOT / "run")
    timed([run, "build"])   # everything set up and built once before the warm timings
    for part in PARTS:
        record(results, f"./run test {part} (warm)", timed([run, "test", part]))
    if "--no-suite" not in argv:
        record(results, "./run test (warm, parts overlapped)", timed([run, "test"]))

    clone = fresh_clone()
    try:
        record(results, "./run build on a fresh clone (uv venv, npm ci, build)", timed(["./run", "build"], cwd=clone))
    finally:
        shutil.rmtree(clone.parent, ignore_errors=True)
    if "--clean-clone" in argv:
        clone = fresh_clone()
        try:
            env = {**os.environ, "CI": "true"}
            record(results, ".ci/run on a clean clone (CI=true)", timed(["bash", ".ci/run"], cwd=clone, env=env))
        finally:
            shutil.rmtree(clone.parent, ignore_errors=True)

    record(results, "bare floor: kernel + numpy, sympy, matplotlib", floor())
    for path in sorted((ROOT / "book").glob("*.ipynb")):
        record(results, f"execute {path.name}", execute(nbformat.read(path, as_version=4)))
    sizes = page_sizes(ROOT / "_build" / "html")
    for name in ("book/intro.html",) + tuple(f"book/{p.stem}.html" for p in sorted((ROOT / "book").glob("*.ipynb"))):
        if name in sizes:
            results[f"page {name} with images [MB]"] = round(sizes[name] / 1e6, 2)
    results["load average at end (1 min)"] = round(os.getloadavg()[0], 1)
    return results


def other_benchmarks() -> None:
    """Every other tools/bench_*.py, each writing its own .bench/<name>.json."""
    for script in sorted((ROOT / "tools").glob("bench_*.py")):
        print(f"bench: running {script.relative_to(ROOT)}", flush=True)
        proc = subprocess.run([sys.executable, "-m", f"tools.{script.stem}"], cwd=ROOT)
        if proc.returncode != 0:
            print(f"bench: {script.relative_to(ROOT)} failed (exit {proc.returncode})", file=sys.stderr)


def show_all() -> None:
    for path in sorted(BENCH.glob("*.json")):
        try:
            data = json.loads(path.read_text())
        except (OSError, ValueError) as e:
            print(f"\n{path.relative_to(ROOT)}: unreadable ({e})")
            continue
        print(f"\n{path.relative_to(ROOT)}")
        if not isinstance(data, dict) or not data:
            print(f"  {data!r}")
            continue
        width = max(len(str(k)) for k in data)
        for k, v in data.items():
            print(f"  {k:<{width}}  {v}")


def main(argv: list[str]) -> int:
    BENCH.mkdir(exist_ok=True)
    if "--only-others" not in argv:
        results = own_benchmarks(argv)
        (BENCH / "bench.json").write_text(json.dumps(results, indent=2) + "\n")
    other_benchmarks()
    show_all()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
