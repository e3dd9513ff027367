"""Re-execute notebooks top to bottom, in place, to refresh their pinned outputs.

    ./run refresh                      # every notebook in book/
    ./run refresh book/exercise4.ipynb # just these

It keeps the diff small: no per-cell timing metadata, no widget state, a fixed
kernelspec, and cell ids as they were. It stops at the first notebook that
raises, leaving that notebook unchanged on disk. Read `git diff` afterwards:
a changed number in a stored output is a changed result.
"""

from __future__ import annotations

import os
import pathlib
import sys
import time

import nbformat
from nbclient import NotebookClient

ROOT = pathlib.Path(__file__).resolve().parent.parent
KERNELSPEC = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}


def refresh(path: pathlib.Path, timeout: int = 600) -> float:
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(
        nb,
        timeout=timeout,
        kernel_name="python3",
        resources={"metadata": {"path": str(path.parent)}},
        record_timing=False,      # no timestamps in cell metadata
        store_widget_state=True,  # nbclient needs it for Output widgets; dropped below (random ids)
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


def main(argv: list[str]) -> int:
    os.environ.setdefault("PYTHONHASHSEED", "0")
    paths = [pathlib.Path(p).resolve() for p in argv] or sorted((ROOT / "book").glob("*.ipynb"))
    for path in paths:
        if not path.exists():
            print(f"refresh: no such notebook: {path}", file=sys.stderr)
            return 2
        print(f"refresh: executing {path.relative_to(ROOT)} ...", flush=True)
        elapsed = refresh(path)
        print(f"refresh: {path.relative_to(ROOT)} done in {elapsed:.1f} s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
