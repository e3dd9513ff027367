"""The package on its own (issue 22): its wheel, installed outside the
repository, runs the command ``robotics1`` with the exam's data.

The fixture builds the wheel with setuptools' PEP 517 ``build_wheel`` (what
``pip wheel --no-build-isolation`` calls, without pip's start-up; nothing
downloaded) from a copy of ``pyproject.toml`` and ``src/`` in a temporary
folder (the build writes ``build/`` and an egg-info beside its sources: not
into the repository), installs it with pip (``--no-deps --no-index``) into a
new virtual environment in a temporary folder, and runs the console command
from another temporary folder, with no ``PYTHONPATH``.

Cheap: the new environment takes numpy, sympy, matplotlib and scipy from the
project's ``.venv`` instead of installing them: one ``.pth`` file names a
folder of links to the entries of ``.venv``'s site-packages, less
robotics1's own (its dist-info and the editable install's ``.pth``, which
points at ``src/``). So robotics1 can only come from the wheel, and the first
test asserts that it does (``robotics1.__file__``, the data file and the
distribution's metadata all lie inside the new environment). About 9 s of
CPU in all, most of it ``robotics1 variant`` drawing its figures; marked
``wheel`` (``-m "not wheel"`` leaves it out).
"""

from __future__ import annotations

import os
import pathlib
import subprocess
import sys
import sysconfig
import zipfile

import pytest

pytestmark = pytest.mark.wheel

ROOT = pathlib.Path(__file__).resolve().parents[1]
DATA = "robotics1/exam/data/midterm-2024-11-22.toml"


def run(*args, cwd, check=True) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV", "ROBOTICS1_MATHJAX")}
    r = subprocess.run([str(a) for a in args], cwd=cwd, env=env, capture_output=True, text=True, timeout=300)
    if check:
        assert r.returncode == 0, f"{args} exited {r.returncode}:\n{r.stdout}\n{r.stderr}"
    return r


def outside_the_repository(path: pathlib.Path) -> pathlib.Path:
    assert not path.resolve().is_relative_to(ROOT), path
    return path


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> pathlib.Path:
    """robotics1's wheel, built from a copy of pyproject.toml and src/."""
    tmp = outside_the_repository(tmp_path_factory.mktemp("wheel"))
    project = tmp / "project"
    project.mkdir()
    (project / "pyproject.toml").write_bytes((ROOT / "pyproject.toml").read_bytes())
    for f in (ROOT / "src" / "robotics1").rglob("*"):
        if f.is_file() and "__pycache__" not in f.parts and f.suffix != ".pyc":
            dest = project / f.relative_to(ROOT)
            dest.parent.mkdir(parents=True, exist_ok=True)
            dest.write_bytes(f.read_bytes())
    run(sys.executable, "-c", "import sys; from setuptools import build_meta; build_meta.build_wheel(sys.argv[1])",
        tmp / "dist", cwd=project)
    (built,) = (tmp / "dist").glob("robotics1-*.whl")
    return built


@pytest.fixture(scope="module")
def venv(wheel, tmp_path_factory) -> pathlib.Path:
    """A new virtual environment outside the repository with the wheel
    installed, and the dependencies linked from .venv (never src/)."""
    tmp = outside_the_repository(tmp_path_factory.mktemp("venv"))
    env = tmp / "env"
    run(sys.executable, "-m", "venv", "--without-pip", env, cwd=tmp)
    python = env / "bin" / "python"
    site = pathlib.Path(run(python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])",
                            cwd=tmp).stdout.strip())
    deps = tmp / "deps"
    deps.mkdir()
    here = {pathlib.Path(sysconfig.get_paths()[k]) for k in ("purelib", "platlib")}
    for d in here:
        for entry in d.iterdir():
            name = entry.name
            if name.startswith(("robotics1", "__editable__")) or name.endswith(".pth") or (deps / name).exists():
                continue
            (deps / name).symlink_to(entry)
    (site / "deps.pth").write_text(f"{deps}\n")
    run(sys.executable, "-m", "pip", "--python", python, "install", "--no-deps", "--no-index", "--quiet",
        "--disable-pip-version-check", wheel, cwd=tmp)
    return env


@pytest.fixture(scope="module")
def elsewhere(tmp_path_factory) -> pathlib.Path:
    """The working directory of the commands: an empty folder outside the repository."""
    return outside_the_repository(tmp_path_factory.mktemp("elsewhere"))


def test_the_wheel_holds_the_data_file_and_the_command(wheel):
    with zipfile.ZipFile(wheel) as z:
        names = z.namelist()
        (entry_points,) = [n for n in names if n.endswith(".dist-info/entry_points.txt")]
        assert "robotics1 = robotics1.cli:run_main" in z.read(entry_points).decode()
        assert DATA in names and z.read(DATA) == (ROOT / "src" / DATA).read_bytes()
    assert "robotics1/exam/__init__.py" in names and "robotics1/models/rppr_robot.py" in names
    assert not [n for n in names if n.startswith(("tests/", "tools/", "book/"))]


def test_robotics1_comes_from_the_wheel(venv, elsewhere):
    out = run(venv / "bin" / "python", "-c",
              "import importlib.metadata as md, robotics1, robotics1.exam as exam\n"
              "print(robotics1.__file__)\n"
              "print(exam.DATA_FILE)\n"
              "print(md.distribution('robotics1').locate_file('robotics1'))\n"
              "print(exam.load_data()['ex4']['pulse_rate'])", cwd=elsewhere).stdout.splitlines()
    inside = venv.resolve()
    for path in out[:3]:
        assert pathlib.Path(path).resolve().is_relative_to(inside), (path, inside)
    assert out[3] == "100"


def test_robotics1_solve_ex5(venv, elsewhere):
    r = run(venv / "bin" / "robotics1", "solve", "ex5", "L=1.5", "p_x=0", "p_y=1.5", "p_z=4", "alpha=0",
            cwd=elsewhere)
    assert "kind = singular-single" in r.stdout and "(1.5708, 4.0000, 0.0000, 0.0000)" in r.stdout, r.stdout


def test_robotics1_solve_ex4_with_the_exams_data(venv, elsewhere):
    lines = run(venv / "bin" / "robotics1", "solve", "ex4", "--exam", cwd=elsewhere).stdout.splitlines()
    for line in ("N = 144000", "n = 20", "J_l = 0.2840", "N_e = 36000", "dtheta_m_rad = -0.3491"):
        assert line in lines, lines


def test_robotics1_variant_is_written(venv, elsewhere):
    out = elsewhere / "variant-7"
    r = run(venv / "bin" / "robotics1", "variant", "--seed", "7", "--out", out, cwd=elsewhere)
    assert "seed 7: 13 independent checks passed" in r.stdout, r.stdout
    for name in ("statement.md", "solution.md", "page.md"):
        assert (out / name).read_text().strip(), name
    figures = sorted(p.name for p in (out / "figures").glob("*.png"))
    assert "ex4-gears.png" in figures and len(figures) >= 5, figures
    assert sorted(p.name for p in elsewhere.iterdir()) == ["variant-7"]    # nothing else written


def test_robotics1_variant_pdf_names_what_is_missing(venv, elsewhere):
    """Installed from the wheel, away from the repository, there is no MathJax (the repository's
    node_modules): ``--pdf`` says what is missing, in one line, before drawing anything."""
    r = run(venv / "bin" / "robotics1", "variant", "--seed", "7", "--pdf", "--out", elsewhere / "paper-7",
            cwd=elsewhere, check=False)
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert r.stderr.startswith("./run variant --seed 7 --pdf: cannot print the PDFs without MathJax 3"), r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and not r.stdout
    assert not (elsewhere / "paper-7").exists()
