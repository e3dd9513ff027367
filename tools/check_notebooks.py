"""Refuse to build from notebooks whose stored outputs cannot be trusted.

The book renders the outputs stored in the notebooks (execute_notebooks is
"off"), so a stored error, a cell that was never run, or cells run out of
order would reach the page. This check fails the build on any of them, the
way an executing build fails on a notebook that raises.
"""

from __future__ import annotations

import pathlib
import sys

import nbformat


def problems(path: pathlib.Path) -> list[str]:
    nb = nbformat.read(path, as_version=4)
    out = []
    counts = []
    for i, cell in enumerate(nb.cells):
        if cell.cell_type != "code" or not cell.source.strip():
            continue
        if cell.execution_count is None:
            out.append(f"cell {i} was never executed")
        else:
            counts.append(cell.execution_count)
        for o in cell.get("outputs", []):
            if o.get("output_type") == "error":
                out.append(f"cell {i} stores an error: {o.get('ename')}: {o.get('evalue')}")
    if counts != list(range(1, len(counts) + 1)):
        out.append("cells were not executed once each, top to bottom (run ./run refresh)")
    return out


def main(argv: list[str]) -> int:
    folder = pathlib.Path(argv[0] if argv else "book")
    bad = 0
    notebooks = sorted(folder.glob("*.ipynb"))
    for path in notebooks:
        for p in problems(path):
            print(f"{path}: {p}", file=sys.stderr)
            bad += 1
    if bad:
        print(f"check_notebooks: {bad} problem(s); refresh with ./run refresh", file=sys.stderr)
        return 1
    print(f"check_notebooks: {len(notebooks)} notebook(s) executed top to bottom, no stored errors")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
