"""check-answer.js fuzzed in Node (see tests/js_fuzz.py): any typed string gives a
verdict and no exception, the same as the package's (robotics1.exam.grading), and a
number outside the tolerance (half a unit of the last decimal asked) is never accepted. The live widgets' fuzz is in
tests/test_jsgen.py, beside the generated module it loads."""

from __future__ import annotations

import random

import pytest

from js_fuzz import CASES, CHECK_RUNNER, ROOT, SLACK, run_node
from robotics1.exam.grading import Alternative, AnswerKey, Box, Condition, Group, grade_group

pytestmark = pytest.mark.property

# ------------------------------------------------------------------ check-answer.js
ALPHABET = "0123456789.,-+eE \u2212xa\u00a0\u2009"


def typed_strings(rng, want: float, decimals: int):
    """What a reader may type: garbage, numbers of every form, and numbers just
    inside and just outside the tolerance."""
    tol = 0.5 * 10 ** -decimals
    yield "".join(rng.choice(ALPHABET) for _ in range(rng.randint(0, 12)))
    yield rng.choice(["", " ", "-", ".", "1e", "e5", "--1", "1..2", "NaN", "Infinity", "-Infinity", "1e999",
                      "-1e999", "1e-999", "0x10", "1_000", "١٢", "½", "1/2", "pi", "none", "free", "\u22121,5"])
    for k in (0.999, 1.0, 1.001, 2.0, 1e6):
        x = want + rng.choice((1, -1)) * k * tol
        yield rng.choice((repr(x), f"{x:.{decimals + 2}f}", f"{x:.6e}", repr(x).replace(".", ",")))
    yield f"{want:.{decimals}f}"


def verdict_ok(case, res):
    """The rule: right only within the tolerance of a numeric key, or on the word itself; and
    the very verdict of the package."""
    typed, want, decimals = case["typed"]["k"], case["want"], case["decimals"]
    assert res == grade_group(case["py_group"], case["typed"]), (case, res)
    assert res["status"] in ("right", "wrong", "empty"), res
    if res["status"] == "right":
        if isinstance(want, str):
            assert typed.strip().lower() == want, (typed, want)
        else:
            t = typed.strip().replace("\u2212", "-").replace(",", ".")
            x = float(t)          # the page accepted it: it must be a plain number
            assert abs(x - want) <= 0.5 * 10 ** -decimals * (1 + SLACK), (typed, want, decimals)


def test_check_answer_gives_a_verdict_and_never_accepts_outside_the_tolerance(tmp_path):
    rng = random.Random(23)
    cases = []
    while len(cases) < CASES:
        want = rng.choice([0.0, 1.5, -2.622022120425379, 1e300, -1e-300, 0.28400000000000003, 144000.0,
                           rng.uniform(-1e3, 1e3), rng.uniform(-1, 1) * 10 ** rng.randint(-12, 12)])
        decimals = rng.choice([0, 1, 2, 3, 4, 6, 12])
        word = rng.random() < 0.1
        angle = rng.random() < 0.2 and abs(want) < 1e6
        for typed in typed_strings(rng, want, decimals):
            value = rng.choice(["free", "none", "regular"]) if word else want
            box = Box("k", "k", None if word else decimals)
            cond = Condition((("k", 1.0),), value, angle and not word)
            g = Group("g", "g", (box,), (Alternative((cond,)),))
            cases.append(dict(want=value, decimals=decimals, typed={"k": typed}, py_group=g,
                              group=AnswerKey("x", (g,)).to_json()["groups"][0]))
    results = run_node(tmp_path, CHECK_RUNNER, [ROOT / "_static" / "check-answer.js"],
                       [{"group": c["group"], "typed": c["typed"]} for c in cases])
    assert len(results) == len(cases)
    for case, res in zip(cases, results):
        if case["group"]["right"][0][0].get("angle"):
            case = dict(case, want=None)    # modulo 2 pi: the package's verdict is the rule
            assert res == grade_group(case["py_group"], case["typed"])
            continue
        verdict_ok(case, res)
