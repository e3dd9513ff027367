r"""The exam's data file, shipped inside the package: ``robotics1/exam/data/midterm-2024-11-22.toml``.

One table per exercise, values as strings (numbers or expressions, parsed
exactly by :func:`robotics1.exam.parse.parse_value`); Exercise 5 has its four
targets in a sub-table. Read with ``tomllib`` (Python 3.11+) or its
backport ``tomli`` (3.10).
"""

from __future__ import annotations

import functools
import pathlib
import sys

if sys.version_info >= (3, 11):
    import tomllib
else:   # Python 3.10: the same parser, from PyPI (a dependency there)
    import tomli as tomllib

__all__ = ["DATA_FILE", "load_data"]

#: The exam's data file, inside the package (found by an installed wheel too).
DATA_FILE = pathlib.Path(__file__).resolve().parent / "data" / "midterm-2024-11-22.toml"


@functools.lru_cache(maxsize=8)
def _load(path: str) -> dict:
    with open(path, "rb") as f:
        return tomllib.load(f)


def load_data(path=None) -> dict:
    """The data file (TOML) as tables of strings; ``path`` defaults to ``DATA_FILE``.

    Examples
    --------
    >>> load_data()["ex4"]["J_m"]
    '7.1e-4'
    """
    tables = _load(str(pathlib.Path(path) if path is not None else DATA_FILE))
    return {name: {k: (dict(v) if isinstance(v, dict) else v) for k, v in table.items()}
            for name, table in tables.items()}
