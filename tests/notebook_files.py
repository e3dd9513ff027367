"""What the tests that read notebooks share: nbformat, and nbval's sanitizing rules, imported
when first used.

nbformat's import (which nbval makes too) takes 2-4 s of CPU: jsonschema builds the grammar of
rfc3987-syntax. pytest-xdist has every worker collect every test file, so a test module that
imported it at its top would make each worker pay that, whether or not it runs the module's
tests. ``nbformat`` here is the module itself the first time one of its names is read.
"""

from __future__ import annotations

import functools
import importlib
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parent.parent


class _Lazy:
    """A module imported when one of its names is first read."""

    def __init__(self, name: str):
        self._name = name

    def __getattr__(self, attr):
        return getattr(importlib.import_module(self._name), attr)


nbformat = _Lazy("nbformat")


@functools.cache
def sanitizers() -> list[tuple[str, str]]:
    """The rules of tools/nbval_sanitize.cfg, as nbval reads them."""
    from nbval.plugin import get_sanitize_patterns

    return get_sanitize_patterns((ROOT / "tools" / "nbval_sanitize.cfg").read_text())


def sanitized(text: str) -> str:
    """What nbval compares: the text after every rule of tools/nbval_sanitize.cfg."""
    for regex, replace in sanitizers():
        text = re.sub(regex, replace, text)
    return text
