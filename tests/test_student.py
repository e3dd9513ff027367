"""The student notebooks (robotics1.student): what each step asks, the checks, and no solution left.

The notebooks are built in memory from book/ (no kernel: the check cells' code
is the package's, called here directly with right and wrong answers).
"""

from __future__ import annotations

import json
import pathlib
import re

import numpy as np
import pytest
import sympy as sp

from robotics1 import exam, student, variants
from robotics1.exam.grading import answer_key
from robotics1.student import ROLE, STEPS, checker, check_formula
from notebook_files import nbformat

BOOK = pathlib.Path(__file__).resolve().parents[1] / "book"
CHAPTERS = sorted(BOOK.glob("exercise*.ipynb"))


def _exercise(path) -> str:
    return "ex" + re.search(r"\d+", path.stem).group(0)


@pytest.fixture(scope="module")
def chapters():
    return {_exercise(p): student.student_chapter(p) for p in CHAPTERS}


@pytest.fixture(scope="module")
def practice():
    return {seed: student.student_practice(seed) for seed in variants.PRACTICE_SEEDS[:1]}


def _role(nb, role):
    return [c for c in nb.cells if c.metadata.get(ROLE) == role]


# ------------------------------------------------------------------ the mapping, once
@pytest.mark.parametrize("path", CHAPTERS, ids=lambda p: p.stem)
def test_every_step_heading_has_its_entry_and_back(path):
    nb = nbformat.read(str(path), as_version=4)
    headings = [int(m.group(1)) for c in nb.cells if c.cell_type == "markdown"
                for m in [student.STEP_HEADING.match(c.source)] if m]
    assert headings == sorted(STEPS[_exercise(path)]), f"{path.name}: steps {headings}"


@pytest.mark.parametrize("ex", sorted(STEPS))
def test_the_steps_grade_every_group_of_the_key_once(ex):
    asked = [g for s in STEPS[ex].values() for g in s.groups]
    names = [g.name for g in answer_key(ex).groups]
    assert sorted(asked) == sorted(names), f"{ex}: steps ask {asked}, the key has {names}"
    for s in STEPS[ex].values():
        assert s.checked != bool(s.remark), f"{ex} step {s.number}: a check or a remark, not both or neither"


# ------------------------------------------------------------------ the notebooks
def _answer_texts(ex: str) -> set[str]:
    """Every answer number of the exam's data as the book prints it (3 and 4 decimals), but the
    short ones that data or labels could hold by chance (0.5000, 1.0000)."""
    if ex == "ex5":
        sols = [exam.solve("ex5", exam.exam_data("ex5", t)) for t in exam.load_data()["ex5"]["targets"]]
    else:
        sols = [exam.solve(ex, exam.exam_data(ex))]
    numbers = []

    def walk(v):
        if isinstance(v, dict):
            for x in v.values():
                walk(x)
        elif isinstance(v, (list, tuple)):
            for x in v:
                walk(x)
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            numbers.append(float(v))

    for s in sols:
        walk(s)
    texts = set()
    for x in numbers:
        for d in (3, 4):
            t = f"{abs(x):.{d}f}"
            if len(t.replace(".", "").strip("0")) >= 3:
                texts.add(t)
        if float(x).is_integer() and abs(x) >= 1000:
            texts.add(str(int(abs(x))))
    return texts


@pytest.mark.parametrize("ex", [f"ex{k}" for k in range(1, 6)])
def test_no_solution_is_left(chapters, ex):
    nb = chapters[ex]
    text = json.dumps(nb)
    for marker in ("solution-start", "solution-end", "result_box(", "Result —", "assert_printed("):
        assert marker not in text, f"{ex}: {marker!r} left in the student notebook"
    leaked = sorted(t for t in _answer_texts(ex) if t in text)
    assert not leaked, f"{ex}: answers of the exam in the student notebook: {leaked[:5]}"


@pytest.mark.parametrize("ex", [f"ex{k}" for k in range(1, 6)])
def test_statement_and_figures_stay_and_each_step_gets_its_cells(chapters, ex):
    nb = chapters[ex]
    nbformat.validate(nb)
    sources = [c.source for c in nb.cells]
    assert any("```{exercise}" in s for s in sources), f"{ex}: the statement is gone"
    assert any(o.get("data", {}).get("image/png") for c in nb.cells if c.cell_type == "code"
               for o in c.get("outputs", [])), f"{ex}: no figure"
    checked = [s.number for s in STEPS[ex].values() if s.checked]
    calls = [c.source for c in _role(nb, "check")]
    assert calls == [f"check.step({k}, answer)" for k in checked]
    assert len(_role(nb, "answer")) == len(checked) and len(_role(nb, "ask")) == len(checked)
    assert len(_role(nb, "remark")) == len(STEPS[ex]) - len(checked)
    assert all(c.execution_count is None for c in nb.cells if c.cell_type == "code")


def test_the_practice_notebook_asks_every_group_and_shows_no_answer(practice):
    seed, nb = next(iter(practice.items()))
    nbformat.validate(nb)
    text = json.dumps(nb)
    assert "solution-start" not in text and "Checked by an independent route" not in text
    variant = variants.draw(seed)
    leaked = []
    for ex in exam.EXERCISES:
        for g in answer_key(ex, variant["data"][ex]).groups:
            decimals = {b.key: b.decimals for b in g.boxes}
            for alt in g.right:
                for c in alt.conditions:
                    dec = decimals.get(c.terms[0][0])
                    if isinstance(c.value, float) and dec:
                        t = f"{abs(c.value):.{dec}f}"
                        if len(t.replace(".", "").strip("0")) >= 3 and t in text:
                            leaked.append((ex, g.name, t))
    assert not leaked, f"answers in the practice notebook: {leaked}"
    groups = [(ex, g.name) for ex in exam.EXERCISES for g in answer_key(
        ex, variant["data"][ex]).groups]
    calls = [c.source for c in _role(nb, "check")]
    assert calls == [f"{ex}.group({name!r}, answer)" for ex, name in groups]
    assert len(_role(nb, "figure")) == 2 and all(c.get("attachments") for c in _role(nb, "figure"))


def test_the_answer_cells_run_and_the_checks_say_empty():
    """The answer cell's code as written (all ...) gives 'empty' verdicts, not errors."""
    nb = student.student_chapter(BOOK / "exercise4.ipynb")
    check = checker("ex4")
    for cell in _role(nb, "answer"):
        scope = {"sp": sp}
        exec(cell.source, scope)
        assert set(scope["answer"].values()) == {...}
    report = check.step(2, {"J_l": ...})
    assert not report.right and "empty" in report.text()


# ------------------------------------------------------------------ the checks
def test_numeric_steps_right_and_wrong():
    check = checker("ex4")
    a = exam.solve("ex4", exam.exam_data("ex4"))
    assert check.step(2, {"J_l": f"{a['J_l']:.3f}"}).right
    wrong = check.step(2, {"J_l": "0.0142"})
    assert not wrong.right and "not this one" in wrong.text()
    assert wrong.report.hints, "the near miss J_m n gets its hint"
    assert check.step(4, {"N": a["N"], "N_e": a["N_e"]}).right       # numbers as numbers
    assert "✔" in check.step(4, {"N": str(a["N"]), "N_e": str(a["N_e"])})._repr_markdown_()
    r_m, r_e, r_l = sp.symbols("r_m r_e r_l", positive=True)
    assert check.step(1, {"n_me": r_e / r_m, "n_el": r_l / r_e, "n": r_l / r_m}).right
    inverted = check.step(1, {"n_me": r_m / r_e, "n_el": r_l / r_e, "n": r_l / r_m})
    assert not inverted.right and "inverse ratio" in inverted.text()


def test_either_yxy_solution_order_is_right():
    check = checker("ex1")
    a = exam.solve("ex1", exam.exam_data("ex1"))
    (p1, c1, s1), (p2, c2, s2) = a["solutions"]
    fmt = lambda v: f"{v:.4f}"   # noqa: E731
    one = {"sigma": fmt(a["sigma"]), "phi1": fmt(p1), "chi1": fmt(c1), "psi1": fmt(s1),
           "phi2": fmt(p2), "chi2": fmt(c2), "psi2": fmt(s2)}
    other = {**one, "phi1": fmt(p2), "chi1": fmt(c2), "psi1": fmt(s2), "phi2": fmt(p1), "chi2": fmt(c1),
             "psi2": fmt(s1)}
    assert check.step(5, one).right and check.step(5, other).right
    assert not check.step(5, {**one, "chi2": fmt(c1)}).right


def test_formulas_any_equivalent_form_right_a_different_one_wrong():
    from robotics1.rotations import rot_x, rot_y, rot_z

    alpha, beta, gamma = sp.symbols("alpha beta gamma", real=True)
    R = rot_z(alpha) @ rot_x(beta) @ rot_y(gamma)
    ex1 = checker("ex1")
    assert ex1.step(1, {"R_in": R}).right
    assert ex1.step(1, {"R_in": sp.expand_trig(sp.expand(R))}).right           # written otherwise
    assert not ex1.step(1, {"R_in": R.T}).right
    fixed = ex1.step(1, {"R_in": rot_y(gamma) @ rot_x(beta) @ rot_z(alpha)})
    assert not fixed.right and "fixed axes" in fixed.text()                    # the near miss's hint
    assert not ex1.step(1, {"R_in": R[:2, :]}).right                           # wrong shape
    other = sp.Symbol("x")
    verdict = check_formula(STEPS["ex1"][1].formulas[0], R.subs(alpha, other))
    assert verdict.status == "wrong" and "x" in verdict.message
    # Rodrigues on the unit sphere: forms that agree only for |r| = 1 are right
    rx, ry, rz, theta = sp.symbols("r_x r_y r_z theta", real=True)
    r = sp.Matrix([rx, ry, rz])
    S = sp.Matrix([[0, -rz, ry], [rz, 0, -rx], [-ry, rx, 0]])
    rod = sp.eye(3) + sp.sin(theta) * S + (1 - sp.cos(theta)) * S * S
    assert ex1.step(2, {"R_fin": rod}).right
    assert ex1.step(2, {"R_fin": r * r.T + (sp.eye(3) - r * r.T) * sp.cos(theta) + S * sp.sin(theta)}).right
    assert "−θ" in ex1.step(2, {"R_fin": rod.T}).text()


def test_inverse_kinematics_either_branch_through_the_forward_kinematics():
    px, py, pz, alpha, L = sp.symbols("p_x p_y p_z alpha L", real=True)
    c = L * sp.cos(alpha)
    ex5 = checker("ex5")
    for sign in (1, -1):
        q3 = sign * sp.sqrt(px**2 + py**2 - c**2)
        q1 = sp.atan2(py * c + px * q3, px * c - py * q3)
        q = sp.Matrix([q1, pz - L * sp.sin(alpha), q3, alpha])
        assert ex5.step(3, {"q": q}).right, sign
        assert not ex5.step(3, {"q": sp.Matrix([q1 + 0.1, q[1], q3, alpha])}).right
    q_sym = sp.symbols("q1:5", real=True)
    assert ex5.step(4, {"det_J": q_sym[2]}).right and not ex5.step(4, {"det_J": -q_sym[2]}).right
    assert ex5.step(6, {"radius": sp.Abs(L * sp.cos(alpha))}).right
    assert ex5.step(6, {"radius": "L*Abs(cos(alpha))"}).right                 # a string sympy parses


def test_the_area_formula_of_the_chapter_is_right():
    q1m, q1M, q2m, q2M, L = sp.symbols("q_1m q_1M q_2m q_2M L", real=True)
    D1, D2 = q1M - q1m, q2M - q2m
    area = D1 * D2 + L * (D1 + (1 + sp.sqrt(2) / 2) * D2) + L**2 * (sp.pi / 4 - sp.Rational(1, 2))
    ex3 = checker("ex3")
    assert ex3.step(5, {"area": area}).right
    assert not ex3.step(5, {"area": D1 * D2}).right
    q1, q2, q3 = sp.symbols("q1 q2 q3", real=True)
    assert ex3.step(4, {"p_e": sp.Matrix([q2 - L * sp.sin(q3), q1 + L * sp.cos(q3), 0])}).right
    assert ex3.step(4, {"p_e": [q2 - L * sp.sin(q3), q1 + L * sp.cos(q3), 0]}).right     # a list


def test_write_all_writes_every_notebook(tmp_path):
    written = student.write_all(tmp_path, BOOK, seeds=())
    assert [p.name for p in written] == [f"exercise{k}-student.ipynb" for k in range(1, 6)]
    for p in written:
        nbformat.validate(nbformat.read(str(p), as_version=4))
    assert student.notebook_name("seed-2") == "practice-seed-2-student.ipynb"
    assert np.isfinite(len(written))


@pytest.mark.parametrize("ex", sorted(STEPS))
def test_the_exams_own_answers_are_right_at_every_numeric_step(ex):
    """Typed from the key's first right alternative (each box's value, at its decimals, as text)."""
    check = checker(ex)
    key = answer_key(ex)
    for step in STEPS[ex].values():
        if not step.groups:
            continue
        typed = {}
        for g in key.groups:
            if g.name in step.groups:
                decimals = {b.key: b.decimals for b in g.boxes}
                for c in g.right[0].conditions:
                    (box, _), = c.terms
                    typed[box] = c.value if isinstance(c.value, str) else f"{c.value:.{decimals[box]}f}"
        report = check.step(step.number, typed)
        assert report.right, f"{ex} step {step.number}: {report.text()}"


def test_the_cylinders_formulas_from_the_model_are_right():
    from robotics1.models.rolling_cylinder import cylinder_pose, initial_pose, rolling
    from robotics1.transforms import rotation_transform

    h, r = sp.symbols("h r", positive=True)
    d, vartheta, varphi = sp.symbols("d vartheta varphi", real=True)
    ex2 = checker("ex2")
    assert ex2.step(1, {"wTc_in": initial_pose(h, r)}).right
    assert ex2.step(2, {"T_d": rolling(d, r)}).right and not ex2.step(2, {"T_d": rolling(-d, r)}).right
    assert ex2.step(3, {"T_2": rotation_transform("z", vartheta) @ initial_pose(h, r) @ rolling(d, r)}).right
    assert ex2.step(4, {"wTc": cylinder_pose(h, r, d, vartheta, varphi)}).right
    assert not ex2.step(4, {"wTc": cylinder_pose(h, r, d, varphi, vartheta)}).right


def test_a_malformed_formula_is_wrong_not_an_error():
    f = STEPS["ex5"][3].formulas[0]
    px, py = sp.symbols("p_x p_y", real=True)
    assert check_formula(f, sp.Matrix([px, py])).status == "wrong"                 # 2 values, not 4
    assert check_formula(f, "p_x +* 2").status == "wrong"                          # not an expression
    assert check_formula(f, [..., ...]).status == "wrong"
    assert check_formula(f, ...).status == "empty"
