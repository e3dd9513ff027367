"""Typing answers into a page's boxes (``_static/check-answer.js``), as a reader does, and holding
the verdicts to the package's (:func:`robotics1.exam.grading.grade_group`): shared by the
Practice pages' test (fixed sets) and the new-set page's (sets drawn in the page)."""

from __future__ import annotations

# For each typed case of one group: sets its values, fires the events a reader's typing fires
# (input on each box, then change on the last: leaving it), and reads the group's verdict, hint
# and boxes. One call per group: [form, group, [typed, ...]] -> [verdict, ...].
#
# While the cases are typed, MathJax's typesetting of the hints is paused (a hint costs the page
# about 8 ms of typesetting, 80 % of this test's time; the verdicts are what is checked here):
# check_hint_typeset checks, once per page, that a hint shown is typeset.
TYPE_CASES = """([form, group, cases]) => {
    const set = document.querySelector(`form[data-exercise="${form}"] fieldset[data-group="${group}"]`);
    const fields = [...set.querySelectorAll('[data-answer]')];
    const typeset = MathJax.typesetPromise;
    MathJax.typesetPromise = () => Promise.resolve();
    try { return cases.map(typed => {
        for (const f of fields) { f.value = typed[f.dataset.answer] ?? ''; f.dispatchEvent(new Event('input')); }
        fields[fields.length - 1].dispatchEvent(new Event('change'));
        return {status: set.classList.contains('right') ? 'right' : set.classList.contains('wrong') ? 'wrong' : '',
                text: set.querySelector('.check-answer-status').textContent,
                hint: set.querySelector('.check-answer-hint').getAttribute('data-hint') || '',
                boxes: Object.fromEntries(fields.map(f => [f.dataset.answer,
                    f.closest('.check-answer-box').classList.contains('right') ? 'right' :
                    f.closest('.check-answer-box').classList.contains('wrong') ? 'wrong' : '']))};
    }); } finally { MathJax.typesetPromise = typeset; }
}"""


def check_through_boxes(page, form: str, key, rng, where: str = "") -> dict:
    """Every group of ``key`` (an :class:`~robotics1.exam.grading.AnswerKey`) typed into the form
    ``form`` of ``page``: each right alternative (one way of typing it), each near miss and two
    garbage inputs; the status, hint and boxes read from the page must be the package's verdict
    (a verdict that is neither right nor wrong shows neither). Returns how many were right and
    how many got a hint."""
    from grading_cases import garbage, miss_cases, right_cases
    from robotics1.exam.grading import grade_group

    seen = {"right": 0, "hint": 0}
    for g in key.groups:
        cases = right_cases(g, rng, per_alt=1) + [t for t, _ in miss_cases(g, rng)] + garbage(g, rng)[:2]
        picks = {b.key: b.choices for b in g.boxes if b.choices}
        # a drop-down holds one of its cases or nothing
        cases = [{k: (v.strip().lower() if v.strip().lower() in picks[k] else "") if k in picks else v
                  for k, v in typed.items()} for typed in cases]
        for typed, got in zip(cases, page.evaluate(TYPE_CASES, [form, g.name, cases]), strict=True):
            want = grade_group(g, typed)
            status = want["status"] if want["status"] in ("right", "wrong") else ""
            at = (where, form, g.name, typed, got, want)
            assert got["status"] == status, at
            assert got["hint"] == (want["hint"] if want["hint"] and status == "wrong" else ""), at
            assert got["boxes"] == {k: v if v in ("right", "wrong") else "" for k, v in want["boxes"].items()}, at
            seen["right"] += status == "right"
            seen["hint"] += bool(got["hint"])
    return seen


def check_hint_typeset(page, form: str, key) -> None:
    """A near miss whose hint holds math, typed into ``form`` as a reader types it (MathJax not
    paused): the hint shown is the key's, and its math is typeset."""
    import random

    from grading_cases import miss_cases

    from robotics1.exam.grading import grade_group

    # (a near miss may equal the answer: R_if^T of a symmetric R_if; the one taken gets its hint)
    group, typed, miss = next((g, t, m) for g in key.groups for t, m in miss_cases(g, random.Random(0))
                              if "$" in m.hint and grade_group(g, t)["hint"] == m.hint)
    fields = {b.key: f"in-{form}-{b.key}" for b in group.boxes}
    for k, ident in fields.items():
        if typed.get(k) is not None and not any(b.choices for b in group.boxes if b.key == k):
            page.fill(f"#{ident}", typed[k])
    page.press(f"#{list(fields.values())[-1]}", "Enter")
    hint = page.locator(f'form[data-exercise="{form}"] fieldset[data-group="{group.name}"] .check-answer-hint')
    assert hint.get_attribute("data-hint") == miss.hint, (form, group.name, typed, hint.get_attribute("data-hint"), miss.hint)
    page.wait_for_function("el => el.querySelectorAll('.math').length > 0 && "
                           "[...el.querySelectorAll('.math')].every(m => m.querySelector('mjx-container'))",
                           arg=hint.element_handle())
