"""The Practice part in the browser: statements first, solutions hidden until
opened, and the answer boxes (_static/check-answer.js) tick a right number and
do not tick a wrong one, offline (file://, network blocked: see conftest.py)."""

from __future__ import annotations

import re

import pytest

from tools.book_pages import PAGES

PRACTICE = [p for p in PAGES if re.fullmatch(r"book/practice/seed-\d+", p)]

BOXES = """() => [...document.querySelectorAll('form.check-answer [data-answer]')].map(f => {
    const form = f.closest('form'), group = f.closest('fieldset').dataset.group;
    const node = document.querySelector(`script.answer-key[data-exercise="${form.dataset.exercise}"]`);
    const key = node ? JSON.parse(node.textContent).groups.find(g => g.name === group) : null;
    // the value of the box in the key's first right alternative (a number or a word), if one condition gives it
    const cond = key ? key.right[0].find(c => c.terms.length === 1 && c.terms[0][0] === f.dataset.answer) : null;
    const tol = key ? key.tols[f.dataset.answer] : null;
    return {id: f.id, tag: f.tagName, box: f.dataset.answer, group, form: form.dataset.exercise,
            decimals: tol ? Math.round(-Math.log10(2 * tol)) : null,
            key: cond ? String(cond.value) : null, keyInSolution: !!(node && node.closest('.solution'))};
})"""

def _boxes(page):
    """The page's boxes (BOXES), their decimals as ints (the browser gives numbers as floats)."""
    return [dict(b, decimals=None if b["decimals"] is None else int(b["decimals"])) for b in page.evaluate(BOXES)]


SEEN = """el => el.checkVisibility({checkOpacity: true, checkVisibilityCSS: true})
                  && el.getBoundingClientRect().height > 0"""


def test_practice_part_is_in_the_book():
    assert len(PRACTICE) >= 3, f"expected a few practice sets in _toc.yml, got {PRACTICE}"
    assert "book/practice/index" in PAGES


@pytest.mark.parametrize("practice_page", PRACTICE)
def test_statements_first_solutions_hidden(visits, practice_page):
    page = visits(practice_page).page
    statements = page.locator(".bd-article .exercise")
    assert statements.count() == 5, f"{practice_page}: {statements.count()} exercise statements"
    assert all(statements.nth(k).is_visible() for k in range(5))
    forms = page.locator(".bd-article form.check-answer")
    assert forms.count() == 5 and all(forms.nth(k).is_visible() for k in range(5))
    state = page.evaluate(f"""() => [...document.querySelectorAll('.bd-article .solution')].map(sol => {{
        const seen = {SEEN};
        const title = sol.querySelector(':scope > .admonition-title');
        const body = [...sol.children].filter(c => c !== title);
        return {{dropdown: sol.classList.contains('dropdown'), title: !!title && seen(title),
                 shown: body.filter(seen).length, body: body.length}};
    }})""")
    assert len(state) == 5
    for k, sol in enumerate(state, start=1):
        assert sol["dropdown"] and sol["title"] and sol["body"] >= 1, f"{practice_page}: solution {k}: {sol}"
        assert sol["shown"] == 0, f"{practice_page}: solution {k} is visible before it is opened"
    figures_out = page.evaluate(f"""() => [...document.querySelectorAll('.bd-article figure')]
        .filter(f => !f.closest('.solution')).map(f => ({SEEN})(f))""")
    assert figures_out and all(figures_out), f"{practice_page}: a statement figure is hidden"


@pytest.mark.parametrize("practice_page", PRACTICE)
def test_no_answer_in_the_visible_page(visits, practice_page):
    """Every answer key sits in a closed solution, and no answer (at the decimals asked) is in the visible text."""
    page = visits(practice_page).page
    boxes = _boxes(page)
    assert len(boxes) >= 15, f"{practice_page}: only {len(boxes)} answer boxes"
    assert all(b["keyInSolution"] for b in boxes), \
        f"{practice_page}: a box without its key inside a solution: {[b['id'] for b in boxes if not b['keyInSolution']]}"
    visible = page.evaluate("() => document.querySelector('.bd-article').innerText")
    leaked = []
    for b in boxes:
        if b["decimals"] is None or b["key"] is None or not re.fullmatch(r"-?[\d.e+-]+", b["key"]):
            continue
        value = float(b["key"])
        if abs(round(value, 2) - value) < 1e-9:      # 0.5, 2.25, 144000: may also be data
            continue
        if f"{value:.{b['decimals']}f}" in visible:
            leaked.append((b["id"], f"{value:.{b['decimals']}f}"))
    assert not leaked, f"{practice_page}: answers visible before the solution is opened: {leaked}"


def _verdict(page, field_id):
    return page.evaluate("""id => { const box = document.getElementById(id).closest('.check-answer-box');
        return {right: box.classList.contains('right'), wrong: box.classList.contains('wrong'),
                text: box.querySelector('.check-answer-verdict').textContent}; }""", field_id)


def _keys(practice_page):
    """The package's answer keys of this practice set (the same data as ``./run variant --seed N``)."""
    from robotics1 import variants
    from robotics1.exam.grading import answer_key

    seed = int(practice_page.rsplit("-", 1)[1])
    data = variants.draw(seed)["data"]
    return {f"p{seed}-{ex}": answer_key(ex, data[ex]) for ex in data}


@pytest.mark.parametrize("practice_page", PRACTICE)
def test_every_alternative_and_near_miss_through_the_boxes(fresh, practice_page):
    """Each group of boxes takes every right alternative (several ways of typing each) and refuses
    every near miss with its hint, in the page, exactly as the package grades them; the
    verdict never shows the answer."""
    import random

    from tests.browser.boxes import check_hint_typeset, check_through_boxes

    visit = fresh(practice_page)
    page = visit.page
    rng = random.Random(5)
    seen = {"right": 0, "hint": 0}
    for form, key in _keys(practice_page).items():
        got = check_through_boxes(page, form, key, rng, practice_page)
        seen = {k: seen[k] + got[k] for k in seen}
    assert seen["right"] >= 20 and seen["hint"] >= 20, seen
    form, key = next(iter(_keys(practice_page).items()))
    check_hint_typeset(page, form, key)
    problems = visit.problems()
    assert not problems, f"{practice_page}: " + "; ".join(problems)


@pytest.mark.parametrize("practice_page", PRACTICE[:1])
def test_typing_ticks_a_right_number_and_marks_a_wrong_one(fresh, practice_page):
    """Real typing: a right number ticks at once, a wrong one is marked after Enter; a case is
    picked from its list."""
    visit = fresh(practice_page)
    page = visit.page
    boxes = _boxes(page)
    numeric = [b for b in boxes if b["tag"] == "INPUT" and b["key"] and re.fullmatch(r"-?[\d.e+-]+", b["key"])
               and b["form"].endswith(("ex3", "ex4"))]
    choices = [b for b in boxes if b["tag"] == "SELECT"]
    assert numeric and choices
    for b in numeric:
        value, d = float(b["key"]), b["decimals"]
        unit = 10.0 ** -d
        field = page.locator(f"#{b['id']}")
        for text in [f"{value:.{d}f}", f"{value + 0.4 * unit:.{d + 2}f}", f"{value - 0.4 * unit:.{d + 2}f}"]:
            field.fill(text)          # ticks at once, while typing
            v = _verdict(page, b["id"])
            assert v["right"] and "✔" in v["text"], f"{practice_page}: {b['id']}: {text!r} (key {value}) not ticked"
        for text in [f"{value + 0.6 * unit:.{d + 2}f}", f"{value - 0.6 * unit:.{d + 2}f}", f"{-value - 1:.{d}f}", "abc"]:
            field.fill(text)
            assert not _verdict(page, b["id"])["right"], f"{practice_page}: {b['id']}: {text!r} ticked (key {value})"
            field.press("Enter")
            v = _verdict(page, b["id"])
            assert v["wrong"] and not v["right"], f"{practice_page}: {b['id']}: {text!r} not marked wrong after Enter"
            assert b["key"] not in v["text"], "the verdict shows the answer"
    for b in choices:
        field = page.locator(f"#{b['id']}")
        field.select_option(b["key"])
        assert _verdict(page, b["id"])["right"], f"{practice_page}: {b['id']}: the right case not ticked"
        other = next(o for o in ("regular", "none") if o != b["key"])
        field.select_option(other)
        v = _verdict(page, b["id"])
        assert v["wrong"] and not v["right"], f"{practice_page}: {b['id']}: a wrong case {other!r} is not marked wrong"
    problems = visit.problems()
    assert not problems, f"{practice_page}: " + "; ".join(problems)


@pytest.mark.parametrize("practice_page", PRACTICE[:1])
def test_solutions_open_and_show_the_answers(pages, practice_page):
    """Each solution opens when its toggle is clicked (the page opened as a reader does), and
    then shows the answers and its figures."""
    visit = pages(practice_page, state="open")
    page = visit.page
    closed = [sol["name"] for sol in visit.opening["after"] if sol["shown"] == 0]
    assert not closed, f"{practice_page}: solutions that do not open when clicked: {closed}"
    text = page.evaluate("() => document.querySelector('.bd-article').innerText")
    boxes = _boxes(page)
    shown = [b for b in boxes if b["decimals"] is not None and b["key"] and re.fullmatch(r"-?[\d.e+-]+", b["key"])
             and f"{float(b['key']):.{b['decimals']}f}" in text]
    assert len(shown) >= len(boxes) // 3, f"{practice_page}: the opened solutions show few of the answers"
    assert page.locator(".bd-article .solution figure img").count() >= 3
    bare = page.evaluate("""() => [...document.querySelectorAll('.bd-article img')]
        .filter(img => (img.getAttribute('alt') || '').trim().split(/\\s+/).length < 3).map(img => img.src.slice(-30))""")
    assert not bare, f"{practice_page}: images without an alt text: {bare}"
    problems = visit.problems()
    assert not problems, f"{practice_page}: " + "; ".join(problems)
