"""pyproject's ``requires-python`` against the source (vermin, pinned in requirements.txt).

``requires-python`` names the oldest Python on which the package imports and
its unit tests pass. Which one that is was found by running them (3.10: see
the comment beside it); what a test can check on any machine is the half of
the claim that the source decides: no file of the package (``src/robotics1``)
and none of its unit tests (``tests/``) uses a feature newer than the Python
named (vermin reads the source, without running it, and knows when each
module, function, keyword argument and syntax of the standard library came).
A feature kept behind a version check (``if sys.version_info >= (3, 11):
import tomllib``, robotics1.exam.datafile) is not counted; a fallback written as
``try: import tomllib / except ImportError:`` would be, so the package uses
the version check.

The check can fail: the last tests give vermin a file with a 3.11-only
construct and see it refused at 3.10, and the package's own guarded import
accepted.
"""

from __future__ import annotations

import pathlib
import re
import subprocess
import sys

import pytest

if sys.version_info >= (3, 11):
    import tomllib
else:   # Python 3.10: the package's own dependency there
    import tomli as tomllib

ROOT = pathlib.Path(__file__).resolve().parents[1]


def requires_python() -> tuple[int, int]:
    """The ``>=3.N`` of pyproject.toml, as (3, N)."""
    spec = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["requires-python"]
    m = re.fullmatch(r">=\s*(\d+)\.(\d+)", spec.strip())
    assert m, f"requires-python should be a plain lower bound '>=3.N', got {spec!r}"
    return int(m[1]), int(m[2])


def vermin(target: tuple[int, int], *paths) -> subprocess.CompletedProcess:
    """vermin on ``paths``: only the uses of features newer than ``target``,
    one process (the files are few; the tests run in parallel already).
    vermin parses with the running Python: ``--pessimistic`` counts a file it
    cannot parse (syntax newer than the running Python) against the target too."""
    return subprocess.run(
        [sys.executable, "-c", "import sys; from vermin.main import main; sys.exit(main())",
         "--no-config-file", "--no-tips", "--violations", "-vv", "--pessimistic", "--processes=1",
         f"--target={target[0]}.{target[1]}-", *map(str, paths)],
        capture_output=True, text=True)


def violated(result: subprocess.CompletedProcess) -> bool:
    """Whether vermin found a feature newer than the target (exit code 1), or a
    file the running Python cannot parse (pessimistic: 'requires ~2, !3', exit code 0)."""
    return result.returncode != 0 or "requires" in result.stdout


def minimum(result: subprocess.CompletedProcess) -> str:
    """vermin's verdict: 'Minimum required versions: 3.10' -> '3.10'."""
    m = re.search(r"Minimum required versions: ([\d., ~!]+)", result.stdout)
    return m[1].strip() if m else "(none printed)"


def test_requires_python_is_a_python_3_lower_bound():
    major, minor = requires_python()
    assert major == 3 and minor >= 8


@pytest.mark.parametrize("where", ["src/robotics1", "tests"])
def test_the_source_needs_no_newer_python_than_requires_python(where):
    claim = requires_python()
    r = vermin(claim, ROOT / where)
    assert not violated(r), (
        f"{where} uses features newer than requires-python >={claim[0]}.{claim[1]} "
        f"(vermin's minimum: {minimum(r)}):\n{r.stdout}{r.stderr}")


def test_the_package_needs_requires_python_itself():
    """The claim is not lower than it has to be either: one version less, and
    vermin finds the feature that needs it (today dataclass(kw_only=True), 3.10)."""
    major, minor = requires_python()
    r = vermin((major, minor - 1), ROOT / "src" / "robotics1")
    assert r.returncode == 1 and minimum(r) == f"{major}.{minor}", r.stdout + r.stderr


NEWER = {
    "an unguarded tomllib import": "import tomllib\n",
    "an except* clause": "try:\n    pass\nexcept* ValueError:\n    pass\n",
    "a try/except ImportError fallback": "try:\n    import tomllib\nexcept ImportError:\n    import tomli as tomllib\n",
}


@pytest.mark.parametrize("code", NEWER.values(), ids=NEWER.keys())
def test_a_3_11_construct_is_refused_at_3_10(tmp_path, code):
    (tmp_path / "newer.py").write_text(code)
    r = vermin((3, 10), tmp_path)
    assert violated(r), r.stdout + r.stderr
    if sys.version_info >= (3, 11):     # on 3.10, except* is a syntax error to vermin's parser: no version named
        assert r.returncode == 1 and minimum(r) == "3.11", r.stdout + r.stderr


def test_the_version_guarded_import_of_the_package_is_accepted_at_3_10(tmp_path):
    """The package's own lines (robotics1.exam.datafile's today), copied: vermin
    does not count a feature behind ``if sys.version_info >= (3, 11):``."""
    guard = re.compile(r"^if sys\.version_info >= \(3, 11\):\n(?:    .*\n|else:.*\n)+", re.M)
    found = [m[0] for f in sorted((ROOT / "src" / "robotics1").rglob("*.py")) for m in guard.finditer(f.read_text())]
    (block,) = [b for b in found if "import tomllib" in b]
    assert "import tomli as tomllib" in block
    (tmp_path / "guarded.py").write_text("import sys\n\n" + block)
    r = vermin((3, 10), tmp_path)
    assert not violated(r), r.stdout + r.stderr
