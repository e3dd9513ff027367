"""`./run variant --seed N` (robotics1.variants): seeded data, answers from
robotics1.exam, independent checks that catch a wrong answer, pages that hide
the answers until the solution is opened."""

from __future__ import annotations

import copy
import pathlib
import json
import re

import numpy as np
import pytest
import sympy as sp
import yaml

from robotics1 import exam
from robotics1 import variants as variant

ROOT = pathlib.Path(__file__).resolve().parents[1]

DRAWN = range(30)   # seeds whose data are drawn and solved (fast); the first few are also checked in full


@pytest.fixture(scope="module")
def drawn():
    """seed -> (variant, answers, solutions)"""
    return {seed: (v := variant.draw(seed), variant.answers_of(s := variant.solve_all(v)), s) for seed in DRAWN}


def test_same_seed_same_data():
    assert variant.draw(7) == variant.draw(7)
    assert variant.draw(7)["data"] != variant.draw(8)["data"]


def test_data_in_meaningful_ranges(drawn):
    for seed, (v, a, _) in drawn.items():
        d = {ex: {k: (x if k in ("axis", "targets") else exam.parse_value(x)) for k, x in t.items()}
             for ex, t in v["data"].items()}
        assert any(exam.parse_value(c) != 0 for c in d["ex1"]["axis"].split(","))
        assert 0 < d["ex1"]["theta"] <= sp.pi
        assert d["ex2"]["h"] > 0 and d["ex2"]["r"] > 0 and d["ex2"]["d"] > 0
        L = d["ex3"]["L"]
        assert d["ex3"]["q1_max"] - d["ex3"]["q1_min"] > 2 * L and d["ex3"]["q2_max"] - d["ex3"]["q2_min"] > 2 * L
        assert 0 < d["ex3"]["q3_max"] - d["ex3"]["q3_min"] <= 2 * sp.pi
        assert all(d["ex4"][k] > 0 for k in exam.KEYS["ex4"])
        assert 2 <= len(d["ex5"]["targets"]) <= 4 and d["ex5"]["L"] > 0


def test_edge_cases_come_up(drawn):
    """Across the drawn seeds: both YXY singularities and theta = pi, every RPPR case."""
    ex1 = {n for v, _, _ in drawn.values() for n in [v["notes"].get("ex1", "")]}
    assert {"edge case: chi = 0", "edge case: chi = pi", "edge case: theta = pi"} <= ex1
    assert sum(a["ex1"]["kind"] == "singular" for _, a, _ in drawn.values()) >= 3
    kinds = [t["kind"] for _, a, _ in drawn.values() for t in a["ex5"]]
    assert {"regular", "singular-single", "singular-infinite", "none"} <= set(kinds)


@pytest.mark.parametrize("seed", [0, 1, 3])
def test_every_answer_checked_independently(seed):
    v, answers, checks = variant.make(seed)
    assert set(checks) == {"ex1", "ex2", "ex3", "ex4", "ex5"}
    assert all(checks[ex] for ex in checks)
    assert len(checks["ex5"]) == len(v["data"]["ex5"]["targets"])


def _broken(answers, ex, change):
    out = copy.deepcopy(answers)
    change(out[ex])
    return out


@pytest.mark.parametrize("ex, change", [
    ("ex1", lambda a: a["R_if"][0].__setitem__(0, a["R_if"][0][0] + 1e-6)),
    ("ex1", lambda a: a["solutions"].reverse() or a["solutions"].__setitem__(0, [a["solutions"][0][0] + 1e-6,
                                                                                *a["solutions"][0][1:]])
     if a["solutions"] else a["fixed"].update({k: v + 1e-6 for k, v in list(a["fixed"].items())[1:]})),
    ("ex2", lambda a: a["wTc"][1].__setitem__(3, a["wTc"][1][3] + 1e-6)),
    ("ex2", lambda a: a["wTc"][0].__setitem__(0, -a["wTc"][0][0] if abs(a["wTc"][0][0]) > 1e-3 else 0.5)),
    ("ex3", lambda a: a["vertices"].__setitem__(1, [a["vertices"][1][0] - 0.01, a["vertices"][1][1] - 0.01])),
    ("ex3", lambda a: a.__setitem__("area", a["area"] * 1.02)),
    ("ex4", lambda a: a.__setitem__("N", a["N"] + 1)),
    ("ex4", lambda a: a.__setitem__("J_l", a["J_l"] * 1.01)),
    ("ex4", lambda a: a.__setitem__("dtheta_m_turns", -a["dtheta_m_turns"])),
    ("ex4", lambda a: a.__setitem__("N_e", a["N_e"] + 1)),
])
@pytest.mark.parametrize("seed", [0, 2])
def test_checks_catch_a_wrong_answer(seed, ex, change, drawn):
    v, answers, solutions = drawn[seed]
    check = exam.EXERCISES[ex].check       # the exercise's own independent check
    check(v["data"][ex], answers[ex], solutions[ex].result)                     # right answers pass
    with pytest.raises(AssertionError):
        check(v["data"][ex], _broken(answers, ex, change)[ex], solutions[ex].result)


def check_ex5(d5, answers):
    """Exercise 5's check of every target of a variant."""
    return [exam.EXERCISES["ex5"].check(dict(L=d5["L"], **t), a) for t, a in zip(d5["targets"], answers)]


def test_ex5_checks_catch_a_wrong_answer(drawn):
    for seed in DRAWN:
        v, answers, _ = drawn[seed]
        kinds = [a["kind"] for a in answers["ex5"]]
        if "none" in kinds and "singular-single" in kinds or seed == DRAWN[-1]:
            break
    d5 = v["data"]["ex5"]
    for k, a in enumerate(answers["ex5"]):
        wrong = copy.deepcopy(answers["ex5"])
        if a["kind"] in ("regular", "singular-single"):
            wrong[k]["solutions"][0][0] += 1e-6
        elif a["kind"] == "singular-infinite":
            wrong[k]["fixed"]["q2"] += 1e-6
        else:   # a reachable target claimed unreachable
            wrong_d5 = copy.deepcopy(d5)
            wrong_d5["targets"][k] = dict(p_x="3", p_y="3", p_z="1", alpha="0")
            with pytest.raises(AssertionError):
                check_ex5(wrong_d5, wrong)
            continue
        with pytest.raises(AssertionError):
            check_ex5(d5, wrong)


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """One variant written by the command (seed 2), shared by the tests that read it."""
    out = tmp_path_factory.mktemp("variants") / "seed-2"
    assert variant.main(["--seed", "2", "--out", str(out)]) == 0
    return out, variant.make(2)


def test_written_variant(written):
    out, (v, solutions, checks) = written
    info = {"answers": variant.answers_of(solutions)}
    for name in ("statement.md", "solution.md", "page.md"):
        assert (out / name).stat().st_size > 1000
    figures = sorted(p.name for p in (out / "figures").iterdir())
    assert figures == ["ex1-frames.png", "ex2-end.png", "ex2-rest.png", "ex3-workspace.png", "ex4-gears.png",
                       "ex5-targets.png"]
    for md in ("statement.md", "solution.md", "page.md"):
        for ref in re.findall(r"\]\((figures/[^)]+)\)|\{figure\} (figures/\S+)", (out / md).read_text()):
            assert (out / (ref[0] or ref[1])).is_file()
    statement = (out / "statement.md").read_text()
    # the statement holds no answer: e.g. none of wTc's entries at 4 decimals, nor the RPPR q's
    a = info["answers"]
    answers = [x for row in a["ex2"]["wTc"][:3] for x in row] + [a["ex3"]["area"], a["ex4"]["J_l"]]
    answers += [x for t in a["ex5"] for q in t["solutions"] for x in q[:3]]
    shown = [f"{x:.4f}" for x in answers if abs(round(x, 2) - x) > 1e-6]
    assert shown and not [s for s in shown if s in statement]
    assert all(s in (out / "solution.md").read_text() or s in (out / "page.md").read_text() for s in shown[:3])


def test_page_keeps_keys_inside_the_solutions(written):
    text = (written[0] / "page.md").read_text()
    # split the page at the solution blocks: the answer keys and the answer numbers only inside
    parts = re.split(r"```\{solution-start\}[^\n]*\n(?:.*?\n)*?```\n|```\{solution-end\}\n```\n", text)
    outside = "".join(parts[0::2])
    inside = "".join(re.findall(r"```\{solution-start\}.*?```\{solution-end\}", text, flags=re.S))
    assert "answer-key" not in outside and inside.count('class="answer-key"') == 5
    keys = [json.loads(k) for k in re.findall(r'<script type="application/json" class="answer-key" '
                                              r'data-exercise="p\d+-ex\d">(.*?)</script>', inside)]
    boxes = [b["key"] for key in keys for g in key["groups"] for b in g["boxes"]]
    # every form has its key (the page's script builds the form's boxes from it: there are none
    # before, and so no number of a key is outside)
    forms = re.findall(r'<form class="check-answer" data-exercise="([^"]+)"', outside)
    assert forms == re.findall(r'class="answer-key" data-exercise="([^"]+)"', inside) and len(forms) == 5
    assert "data-answer" not in outside and len(boxes) >= 40


def test_toc_lists_the_practice_seeds():
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    practice = next(p for p in toc["parts"] if p["caption"] == "Practice")
    files = [c["file"] for c in practice["chapters"]]
    assert files == (["book/practice/index"] + [f"book/practice/seed-{s}" for s in variant.PRACTICE_SEEDS]
                     + ["book/practice/new"])


def test_cli_rejects_a_bad_seed():
    with pytest.raises(SystemExit):
        variant.main(["--seed", "-1"])


def test_ranges_of_numbers_stay_exact():
    v = variant.draw(11)
    for ex, table in v["data"].items():
        for k, x in table.items():
            if k == "targets":
                for t in x:
                    assert all(isinstance(exam.parse_value(c), sp.Expr) for c in t.values())
            elif k != "axis":
                value = exam.parse_value(x)
                assert not value.has(sp.Float), (ex, k, x)     # exact: rationals, pi, sqrt
    assert np.isfinite(float(exam.parse_value(v["data"]["ex4"]["J_m"])))
