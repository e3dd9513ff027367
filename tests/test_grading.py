"""The answer keys (robotics1.exam.grading): every correct alternative is accepted, the near
misses of the usual mistakes are refused with their hints, nothing outside the tolerance is
accepted, and the Practice pages' script (_static/check-answer.js, in Node) gives the very
same verdicts as the package on every case."""

from __future__ import annotations

import json
import math
import random
import shutil
import subprocess

import pytest

from grading_cases import garbage, keys_of, miss_cases, right_cases
from robotics1 import exam
from robotics1.exam.grading import answer_key, grade_group, parse_typed

ROOT = __import__("pathlib").Path(__file__).resolve().parent.parent
KEYS = keys_of()


@pytest.fixture(scope="module")
def cases():
    """(key name, group, typed, expected) for every key, group and case, drawn from a fixed seed."""
    rng = random.Random(11)
    out = []
    for name, key in KEYS.items():
        for g in key.groups:
            out += [(name, g, t, "right") for t in right_cases(g, rng)]
            out += [(name, g, t, m) for t, m in miss_cases(g, rng)]
            out += [(name, g, t, None) for t in garbage(g, rng)]
    return out


def test_every_right_alternative_is_accepted(cases):
    for name, g, typed, expected in cases:
        if expected == "right":
            v = grade_group(g, typed)
            assert v["status"] == "right", (name, g.name, typed, v)
            assert set(v["boxes"].values()) == {"right"}, (name, g.name, typed, v)


def test_every_near_miss_is_refused_with_a_hint(cases):
    checked = 0
    for name, g, typed, miss in cases:
        if miss in ("right", None):
            continue
        v = grade_group(g, typed)
        if v["status"] == "right":     # this data makes the mistake harmless (e.g. a zero angle)
            continue
        checked += 1
        assert v["hint"], (name, g.name, typed, miss.hint)
        earlier = g.misses[:g.misses.index(miss) + 1]
        assert v["hint"] in [m.hint for m in earlier], (name, g.name, v["hint"], miss.hint)
    assert checked > 300


def test_nothing_outside_the_tolerance_is_accepted(cases):
    """A right verdict means some right alternative holds within half a unit of the last
    decimal asked, checked here from the typed numbers themselves."""
    for name, g, typed, expected in cases:
        v = grade_group(g, typed)
        if v["status"] != "right":
            continue
        tol = {b.key: b.tol for b in g.boxes}
        vals = {k: parse_typed(typed.get(k)) for k in tol}

        def holds(c):
            if isinstance(c.value, str):
                return vals[c.keys[0]] == c.value
            if any(not isinstance(vals[k], float) for k in c.keys):
                return False
            diff = sum(coef * vals[k] for k, coef in c.terms) - c.value
            if c.angle:
                diff = math.remainder(diff, 2 * math.pi)
            return abs(diff) <= sum(abs(coef) * tol[k] for k, coef in c.terms) * (1 + 1e-9)

        assert any(all(holds(c) for c in alt.conditions) for alt in g.right), (name, g.name, typed)


def _box_values(group, alt):
    return {c.keys[0]: c.value for c in alt.conditions if len(c.terms) == 1}


def test_the_issue_s_near_misses():
    """The mistakes the exercises are known for, each with its own hint."""
    k1 = KEYS["seed1-ex1"]                   # regular
    R = k1.group("R_if")
    right = _box_values(R, R.right[0])
    transposed = {f"R_if_{i}{j}": f"{right[f'R_if_{j}{i}']:.4f}" for i in (1, 2, 3) for j in (1, 2, 3)}
    assert r"\boldsymbol{R}_{if}^T" in k1.grade(transposed, groups=("R_if",)).hints[0]
    angles = k1.group("angles")
    plus, minus = (_box_values(angles, a) for a in angles.right)
    typed = {k: f"{v:.4f}" for k, v in plus.items()}
    assert k1.grade(typed, groups=("angles",)).right
    typed["psi1"] = f"{minus['psi1']:.4f}"             # the other solution's psi with this one's phi
    assert "different solutions" in k1.grade(typed, groups=("angles",)).hints[0]
    typed = {k: f"{math.degrees(v):.2f}" for k, v in plus.items()}
    assert "Degrees" in k1.grade(typed, groups=("angles",)).hints[0]
    typed = {k: f"{-v:.4f}" if k.startswith("chi") else f"{v:.4f}" for k, v in plus.items()}
    assert not k1.grade(typed, groups=("angles",)).right          # a sign flipped
    k4 = answer_key("ex4")
    assert "square" in k4.grade({"J_l": f"{0.284 / 20:.5f}"}, groups=("J_l",)).hints[0]
    k2 = answer_key("ex2")
    T = exam.solve("ex2", exam.exam_data("ex2"))["wTc"]
    typed = {f"R_{i}{j}": f"{T[j - 1][i - 1]:.4f}" for i in (1, 2, 3) for j in (1, 2, 3)}
    assert "transpose" in k2.grade(typed, groups=("R",)).hints[0]


def test_a_singular_case_takes_any_member_of_its_family():
    singular = [k for k in KEYS.values() if k.exercise == "ex1" and len(k.group("angles").right) == 4]
    assert singular, "no singular YXY case among the seeds"
    g = singular[0].group("angles")
    comb = next(c for c in g.right[0].conditions if len(c.terms) == 2)
    chi = next(c.value for c in g.right[0].conditions if c.keys == ("chi1",))
    sign = comb.terms[1][1]
    for phi in (-2.0, 0.0, 1.25, 7.0):
        psi = (comb.value - phi) / sign
        typed = {"phi1": f"{phi:.4f}", "chi1": f"{chi:.4f}", "psi1": f"{psi:.4f}",
                 "phi2": "free", "chi2": f"{chi:.4f}", "psi2": f"{comb.value:.4f}"}
        assert grade_group(g, typed)["status"] == "right", typed
        typed["psi1"] = f"{psi + 0.01:.4f}"
        assert grade_group(g, typed)["status"] == "wrong"


def test_grading_names_unknown_groups():
    with pytest.raises(ValueError, match="groups: expected names of J_l, ddtheta_l"):
        answer_key("ex4").grade({}, groups=("J",))


NODE_RUNNER = r"""
const fs = require("fs");
const api = require(process.argv[2]);
const cases = JSON.parse(fs.readFileSync(0, "utf8"));
process.stdout.write(JSON.stringify(cases.map(c => api.gradeGroup(c.group, c.typed))));
"""


@pytest.mark.skipif(shutil.which("node") is None, reason="needs Node.js")
def test_the_page_s_script_gives_the_package_s_verdicts(cases, tmp_path):
    """Every case above, graded by check-answer.js in Node from the key's JSON, gets exactly the
    package's verdict (status, every box, the hint)."""
    jsons = {name: {g["name"]: g for g in key.to_json()["groups"]} for name, key in KEYS.items()}
    payload = [{"group": jsons[name][g.name], "typed": {k: str(v) for k, v in typed.items()}}
               for name, g, typed, _ in cases]
    runner = tmp_path / "runner.js"
    runner.write_text(NODE_RUNNER)
    out = subprocess.run(["node", str(runner), str(ROOT / "_static" / "check-answer.js")],
                         input=json.dumps(payload), capture_output=True, text=True, check=True)
    js = json.loads(out.stdout)
    assert len(js) == len(cases) > 1000
    for (name, g, typed, _), got in zip(cases, js):
        want = grade_group(g, {k: str(v) for k, v in typed.items()})
        assert got == want, (name, g.name, typed, got, want)
