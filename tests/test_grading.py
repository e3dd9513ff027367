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

import numpy
import pytest
import sympy

from grading_cases import garbage, keys_of, miss_cases, right_cases
from robotics1 import exam
from robotics1.exam.grading import MARKS, answer_key, grade_group, parse_typed

ROOT = __import__("pathlib").Path(__file__).resolve().parent.parent
@pytest.fixture(scope="module")
def keys():
    """The answer keys of the exam and of six variants (made in a fixture, not at import, so that
    mutation testing attributes the package's calls to these tests)."""
    return keys_of()


@pytest.fixture(scope="module")
def cases(keys):
    """(key name, group, typed, expected) for every key, group and case, drawn from a fixed seed."""
    rng = random.Random(11)
    out = []
    for name, key in keys.items():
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


def test_the_issue_s_near_misses(keys):
    """The mistakes the exercises are known for, each with its own hint."""
    k1 = keys["seed1-ex1"]                   # regular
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


def test_a_singular_case_takes_any_member_of_its_family(keys):
    singular = [k for k in keys.values() if k.exercise == "ex1" and len(k.group("angles").right) == 4]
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
def test_the_page_s_script_gives_the_package_s_verdicts(keys, cases, tmp_path):
    """Every case above, graded by check-answer.js in Node from the key's JSON, gets exactly the
    package's verdict (status, every box, the hint)."""
    jsons = {name: {g["name"]: g for g in key.to_json()["groups"]} for name, key in keys.items()}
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


def test_typed_values_are_read_as_the_page_reads_them():
    assert parse_typed(" \u22121,5 ") == -1.5 and parse_typed("2") == 2.0 and parse_typed(3) == 3.0
    assert parse_typed("Free") == "free" and parse_typed("\u00a0none\t") == "none"
    assert parse_typed("") is None and parse_typed("   ") is None and parse_typed(None) is None
    assert parse_typed(...) is None                                      # a student notebook's blank
    assert parse_typed(sympy.Rational(1, 4)) == 0.25 and parse_typed(numpy.float32(0.5)) == 0.5
    assert parse_typed(sympy.Symbol("free")) == "free"                   # not a number: its text
    assert parse_typed("1e3") == 1000.0 and parse_typed(".5") == 0.5 and parse_typed("1.") == 1.0
    assert parse_typed("1.2.3") == "1.2.3" and parse_typed("0x10") == "0x10" and parse_typed("1_0") == "1_0"


def test_the_report_in_words():
    key = answer_key("ex4")
    report = key.grade({"J_l": "0.0142", "N": "144000"}, groups=("J_l", "N", "N_e"))
    assert report.groups == {"J_l": "wrong", "N": "right", "N_e": "empty"} and not report.right
    assert report.boxes == {"J_l": "wrong", "N": "right", "N_e": "empty"}
    text = report.text().split("\n")
    assert text == ["$J_l$ [kg m²]: ✘ not this one", "  wrong: J_l", "$N$ [pulses/turn]: ✔ right",
                    "$N_e$ [disc lines]: (empty)", "Hint: " + report.hints[0]]
    assert report._repr_markdown_() == "\n\n".join(text)
    assert key.grade({"J_l": "0.284"}, groups=("J_l",)).text() == "$J_l$ [kg m²]: ✔ right"
    T = exam.solve("ex2", exam.exam_data("ex2"))["wTc"]
    half = answer_key("ex2").grade({"p_x": f"{T[0][3]:.4f}"}, groups=("p",))
    assert half.text() == "$O_c$: … incomplete" and half.boxes == {"p_x": "right", "p_y": "empty", "p_z": "empty"}


def test_a_box_s_tolerance_is_half_a_unit_of_its_last_decimal():
    from robotics1.exam.grading import Box

    assert Box("x", "x", 4).tol == 0.5e-4 and Box("x", "x", 0).tol == 0.5 and Box("x", "x", None).tol == 0.0


def test_the_key_as_the_page_reads_it():
    key = answer_key("ex1", {"alpha": "0", "beta": "0", "gamma": "pi/3", "axis": "0, 1, 0", "theta": "pi/6"})
    data = json.loads(key.dumps())
    assert data == key.to_json() and data["exercise"] == "ex1"
    # compact (the page carries five of them)
    marks = json.dumps(MARKS, separators=(",", ":"))
    assert key.dumps().startswith('{"exercise":"ex1","marks":' + marks + ',"groups":[{"name":"R_if","title":')
    # the boxes, from which the page builds the form: a matrix's entries with their cells, a
    # case with its choices
    R_if = data["groups"][0]
    assert R_if["symbol"] == r"\boldsymbol{R}_{if}" and R_if["tols"]["R_if_11"] == 5e-05
    assert R_if["boxes"][5] == {"key": "R_if_23", "label": "$(\\boldsymbol{R}_{if})_{23}$", "decimals": 4,
                                "asked": "4 decimals", "cell": [2, 3]}
    kind = answer_key("ex5").to_json()["groups"][0]
    assert kind["boxes"] == [{"key": "kind1", "label": kind["title"], "decimals": None, "asked": "",
                              "choices": ["regular", "singular-single", "singular-infinite", "none"]}]
    assert data["groups"][1]["symbol"] == "" and "cell" not in data["groups"][1]["boxes"][0]
    # the verdict words the page writes are the package's (check-answer.js types none)
    assert data["marks"] == MARKS
    assert [g["name"] for g in data["groups"]] == ["R_if", "sigma", "angles"]
    angles = data["groups"][2]
    assert angles["tols"] == {k: 5e-05 for k in ("phi1", "chi1", "psi1", "phi2", "chi2", "psi2")}
    assert len(angles["right"]) == 4          # singular: the family or "free", in each row
    conds = [c for alt in angles["right"] for c in alt]
    assert {"terms": [["phi1", 1.0], ["psi1", 1.0]], "value": conds[1]["value"], "angle": True} in conds
    assert {"terms": [["phi1", 1.0]], "value": "free"} in conds
    assert all("tol" not in c for c in conds)
    degrees = [m for g in answer_key("ex1").to_json()["groups"] for m in g["misses"] if "Degrees" in m["hint"]]
    assert degrees and all(c["tol"] == 0.05 and c["period"] == 360 and "angle" not in c
                           for m in degrees for c in m["conditions"])


def _g(right, boxes=("a", "b"), misses=()):
    from robotics1.exam.grading import Alternative, Box, Group

    return Group("g", "g", tuple(Box(k, k, 4) for k in boxes), tuple(Alternative(tuple(a)) for a in right),
                 tuple(misses))


def test_the_verdicts_of_a_group_step_by_step():
    """Empty, incomplete, pending, right and wrong, box by box, on groups made by hand."""
    from robotics1.exam.grading import Alternative, combination, equal, value_box

    g = _g([equal("ab", (1, 2)), equal("ab", (-1, -2))],
           misses=[Alternative(equal("ab", (2, 1)), "swapped")])
    assert grade_group(g, {}) == {"status": "empty", "boxes": {"a": "empty", "b": "empty"}, "hint": ""}
    assert grade_group(g, {"a": "1"}) == {"status": "incomplete", "boxes": {"a": "right", "b": "empty"}, "hint": ""}
    assert grade_group(g, {"b": "-2"}) == {"status": "incomplete", "boxes": {"a": "empty", "b": "right"}, "hint": ""}
    assert grade_group(g, {"a": "7"}) == {"status": "wrong", "boxes": {"a": "wrong", "b": "empty"}, "hint": ""}
    assert grade_group(g, {"a": "1", "b": "3"}) == {"status": "wrong", "boxes": {"a": "right", "b": "wrong"},
                                                   "hint": ""}
    assert grade_group(g, {"a": "-1", "b": "-2"})["status"] == "right"
    assert grade_group(g, {"a": "2", "b": "1"}) == {"status": "wrong", "boxes": {"a": "wrong", "b": "wrong"},
                                                   "hint": "swapped"}
    # a combination waits for both its boxes; its tolerance is the sum of theirs
    c = _g([(combination({"a": 1, "b": 1}, 1.0, angle=True),)])
    assert grade_group(c, {"a": "0.5"}) == {"status": "incomplete", "boxes": {"a": "pending", "b": "empty"},
                                            "hint": ""}
    assert grade_group(c, {"a": "0.5", "b": "0.50008"})["status"] == "right"      # 8e-5 < 5e-5 + 5e-5
    assert grade_group(c, {"a": "0.5", "b": "0.50011"})["status"] == "wrong"
    # angles modulo 2 pi: two turns off too
    t = _g([(value_box("a", 3.0, angle=True),)], boxes=("a",))
    for typed in (3.0 - 4 * math.pi, 3.0 + 2 * math.pi, 3.0 - 2 * math.pi):
        assert grade_group(t, {"a": f"{typed:.4f}"})["status"] == "right", typed
    assert grade_group(_g([(value_box("a", 3.0),)], boxes=("a",)), {"a": f"{3 - 2 * math.pi:.4f}"})["status"] == "wrong"
    # the best alternative, box by box: the one that holds most, the first of a tie
    first_b = _g([equal("b", (9,)), equal("ab", (1, 2))])
    assert grade_group(first_b, {"a": "1"})["boxes"] == {"a": "right", "b": "empty"}
    tie = _g([equal("a", (1,)), equal("b", (2,))])
    assert grade_group(tie, {"a": "1", "b": "2"}) == {"status": "right", "boxes": {"a": "right", "b": "pending"},
                                                     "hint": ""}


def test_degree_misses_of_the_angles_only():
    from robotics1.exam.grading import (DEGREE_PERIOD, DEGREE_TOL, Alternative, Condition, combination, degree_misses,
                                        equal, value_box)

    alt = Alternative((value_box("a", 0.01, angle=True), value_box("b", 2.0, angle=True), value_box("c", 3.0),
                       combination({"a": 1, "b": 1}, 1.0, angle=True), value_box("d", 1.0, angle=True)))
    (miss,) = degree_misses([alt], {"a", "b", "c"})
    assert miss.conditions == (Condition((("b", 1.0),), math.degrees(2.0), False, DEGREE_TOL, DEGREE_PERIOD),)
    assert miss.hint == r"Degrees? The angles are asked in radians (multiply degrees by $\pi/180$)."
    # in degrees as in radians, modulo a turn: -pi typed as 180 (or -180, 540) is "degrees"
    from robotics1.exam.grading import Box, Group, grade_group

    (half,) = degree_misses([Alternative((value_box("q", -math.pi, angle=True),))], {"q"})
    g = Group("g", "g", (Box("q", "q", 4),), (Alternative((value_box("q", -math.pi, angle=True),)),), (half,))
    for typed in ("180", "-180.0", "540", "179.96"):
        assert grade_group(g, {"q": typed})["hint"] == half.hint, typed
    assert grade_group(g, {"q": "179.9"})["hint"] == "" and grade_group(g, {"q": "90"})["hint"] == ""
    assert degree_misses([alt], {"d"}, hint="h")[0].hint == "h"
    assert degree_misses([Alternative((value_box("a", 0.005, angle=True),))], {"a"}) == ()
    assert equal("a", (1,))[0].angle is False and equal("a", (1,), tol=0.1)[0].tol == 0.1


def test_the_building_blocks():
    from robotics1.exam.grading import combination, matrix_boxes, matrix_group

    boxes = matrix_boxes("T", r"\boldsymbol{T}", 2, 3, decimals=2)
    assert [b.key for b in boxes] == ["T_11", "T_12", "T_13", "T_21", "T_22", "T_23"]
    assert boxes[5].label == r"$(\boldsymbol{T})_{23}$" and {b.decimals for b in boxes} == {2}
    g = matrix_group("T", "T", r"\boldsymbol{T}", [[1, 2, 3], [4, 5, 6]], 2, 3, [([[0] * 3] * 2, "zero")])
    assert g.symbol == r"\boldsymbol{T}" and g.boxes[0].label == r"$(\boldsymbol{T})_{11}$"
    assert [c.value for c in g.right[0].conditions] == [1, 2, 3, 4, 5, 6] and g.misses[0].hint == "zero"
    assert combination({"a": 1, "b": -1}, 2).angle is False
    assert parse_typed(True) == "true"          # a bool is not a number
    with pytest.raises(ValueError, match="got J, K.$"):
        answer_key("ex4").grade({}, groups=("J", "K"))
    T = exam.solve("ex2", exam.exam_data("ex2"))["wTc"]
    two = answer_key("ex2").grade({"p_x": "9", "p_y": "9", "p_z": f"{T[2][3]:.4f}"}, groups=("p",))
    assert two.text().split("\n")[:2] == ["$O_c$: ✘ not this one", "  wrong: p_x, p_y"]
