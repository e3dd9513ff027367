"""Re-execute notebooks top to bottom, in place, to refresh their pinned outputs.

    ./run refresh                      # every notebook in book/
    ./run refresh book/exercise4.ipynb # just these

It keeps the diff small: no per-cell timing metadata, no widget state, a fixed
kernelspec, and cell ids as they were. Notebooks run side by side, one kernel
each, on as many processes as cores (JOBS=n to change); a notebook that
raises is left unchanged on disk and the command fails. Read `git diff`
afterwards: a changed number in a stored output is a changed result.
"""

from __future__ import annotations

import concurrent.futures
import os
import pathlib
import sys
import time
import traceback

import nbformat
from nbclient import NotebookClient

ROOT = pathlib.Path(__file__).resolve().parent.parent
KERNELSPEC = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}
# Run in each kernel before the first cell: every figure output then states its smallest
# font size (robotics1.plotting.pngmeta), which the book's legibility test reads. Importing
# the package does not do it (no side effects); the stored outputs are this tool's job.
PNG_METADATA = ("--IPKernelApp.exec_lines=['from robotics1.plotting.pngmeta import enable_in_ipython; "
                "enable_in_ipython()']")


def refresh(path: pathlib.Path, timeout: int = 600) -> float:
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(
        nb,
        timeout=timeout,
        kernel_name="python3",
        resources={"metadata": {"path": str(path.parent)}},
        record_timing=False,      # no timestamps in cell metadata
        store_widget_state=True,  # nbclient needs it for Output widgets; dropped below (random ids)
        extra_arguments=[PNG_METADATA],
    )
    start = time.perf_counter()
    client.execute()
    elapsed = time.perf_counter() - start
    for cell in nb.cells:
        cell.metadata.pop("execution", None)
        if cell.cell_type == "code":
            cell.metadata.pop("scrolled", None)
            cell.metadata.pop("collapsed", None)
            for out in cell.get("outputs", []):
                # A widget view points at a model by a random id, and the model's
                # state is not stored (see above): no front end could show it
                # again, so keep only its text fallback. The widget itself is
                # rebuilt whenever the cell runs in JupyterLab.
                out.get("data", {}).pop("application/vnd.jupyter.widget-view+json", None)
    nb.metadata.pop("widgets", None)  # widget state: random model ids, and the HTML uses static stand-ins
    nb.metadata["kernelspec"] = KERNELSPEC
    nbformat.validate(nb)
    nbformat.write(nb, path)
    return elapsed


def _refresh_one(path: pathlib.Path) -> tuple[bool, str]:
    """Refresh one notebook: (it passed, the line to print). An error is reported, not raised."""
    name = path.relative_to(ROOT)
    try:
        return True, f"refresh: {name} done in {refresh(path):.1f} s"
    except Exception as e:  # the notebook raised: it stays as it was on disk
        detail = "".join(traceback.format_exception_only(type(e), e)).strip()
        return False, f"refresh: {name} FAILED, left unchanged: {detail}"


def main(argv: list[str]) -> int:
    os.environ.setdefault("PYTHONHASHSEED", "0")
    paths = [pathlib.Path(p).resolve() for p in argv] or sorted((ROOT / "book").glob("*.ipynb"))
    for path in paths:
        if not path.exists():
            print(f"refresh: no such notebook: {path}", file=sys.stderr)
            return 2
    jobs = max(1, min(len(paths), int(os.environ.get("JOBS") or os.cpu_count() or 1)))
    print(f"refresh: executing {len(paths)} notebook(s) on {jobs} process(es) ...", flush=True)
    failed = False
    with concurrent.futures.ProcessPoolExecutor(max_workers=jobs) as pool:
        for ok, line in pool.map(_refresh_one, paths):
            print(line, flush=True)
            failed |= not ok
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
