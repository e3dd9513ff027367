"""The command line robotics1.cli (``./run solve``, ``robotics1 solve``).

Text and JSON agree, ``--exam`` fills in the exam's data, and bad data give
one line naming the datum, exit code 2, no traceback. The answers it prints:
tests/test_exam_answers.py.
"""

from __future__ import annotations

import json
import pathlib
import subprocess
import sys

import numpy as np
import pytest

from robotics1 import cli

ROOT = pathlib.Path(__file__).resolve().parents[1]
SOLVE = [sys.executable, "-m", "robotics1", "solve"]   # what ./run solve runs


def solve_main(argv):
    return cli.solve_main(list(argv))


def run_solve(*args):
    return subprocess.run([*SOLVE, *args], capture_output=True, text=True, cwd=ROOT)


# ------------------------------------------------------------------ the command
def test_cli_text_and_json_agree(capsys):
    """The real process prints the text; main() in-process the JSON (no second interpreter)."""
    args = ["ex5", "L=1.5", "p_x=2", "p_y=2", "p_z=4", "alpha=-pi/4"]
    text = run_solve(*args)
    assert text.returncode == 0, text.stderr
    assert "(1.9718, 5.0607, 2.6220, -0.7854)" in text.stdout
    assert solve_main([*args, "--json"]) == 0
    answers = json.loads(capsys.readouterr().out)
    assert answers["kind"] == "regular"
    np.testing.assert_allclose(answers["solutions"][1], [-0.4010, 5.0607, -2.6220, -0.7854], atol=5e-5)


def test_cli_exam_defaults_and_override(capsys):
    assert solve_main(["ex4", "--exam", "pulse_rate=200", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["dtheta_m_turns"] == pytest.approx(-80 * 200 / 144000)
    assert solve_main(["ex5", "--exam", "r_d3"]) == 0
    assert "kind = none" in capsys.readouterr().out


@pytest.mark.parametrize("args, datum", [
    (["ex3", "L=0.5", "q1_min=0", "q1_max=0.9", "q2_min=0", "q2_max=3", "q3_min=-3*pi/4", "q3_max=0"], "q1_max"),
    (["ex3", "L=0.5", "q1_min=0", "q1_max=3", "q2_min=0", "q2_max=1", "q3_min=-3*pi/4", "q3_max=0"], "q2_max"),
    (["ex1", "alpha=0", "beta=0", "gamma=0", "axis=0,0,0", "theta=1"], "axis"),
    (["ex1", "alpha=0", "beta=0", "gamma=0", "axis=0,1", "theta=1"], "axis"),
    (["ex2", "h=0.5", "r=-0.1", "d=1", "vartheta=0", "varphi=0"], "r"),
    (["ex4", "--exam", "r_e=-40"], "r_e"),
    (["ex2", "h=0.5", "r=0.1", "d=1", "vartheta=0"], "varphi"),
    (["ex2", "h=0.5", "r=0.1", "d=1", "vartheta=0", "varphi=0", "phi=1"], "phi"),
    (["ex5", "L=1.5", "p_x=a", "p_y=0", "p_z=0", "alpha=0"], "p_x"),
    (["ex5", "L=0", "p_x=1", "p_y=0", "p_z=0", "alpha=0"], "L"),
    (["ex6"], "exercise"),
])
def test_cli_bad_data_one_line_exit_2(args, datum, capsys):
    """In-process (fast): main() returns 2 and prints one line to stderr, naming the datum."""
    assert solve_main(args) == 2
    out, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert out == "" and len(lines) == 1 and f": {datum}" in lines[0], err


def test_cli_bad_data_process():
    """The real process: exit code 2, one line, no traceback."""
    r = run_solve("ex3", "L=0.5", "q1_min=0", "q1_max=0.9", "q2_min=0", "q2_max=3", "q3_min=-3*pi/4", "q3_max=0")
    assert r.returncode == 2 and r.stdout == "" and "Traceback" not in r.stderr
    assert r.stderr.count("\n") == 1 and "q1_max" in r.stderr
