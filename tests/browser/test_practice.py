"""The Practice part in the browser: statements first, solutions hidden until
opened, and the answer boxes (_static/check-answer.js) tick a right number and
do not tick a wrong one, offline (file://, network blocked: see conftest.py)."""

from __future__ import annotations

import re

import pytest

from tools.book_pages import PAGES

PRACTICE = [p for p in PAGES if re.fullmatch(r"book/practice/seed-\d+", p)]

BOXES = """() => [...document.querySelectorAll('form.check-answer [data-answer]')].map(f => {
    const key = [...document.querySelectorAll('.answer-key')].find(k => k.dataset.key === f.dataset.answer);
    return {id: f.id, tag: f.tagName, decimals: f.dataset.decimals === undefined ? null : +f.dataset.decimals,
            key: key ? key.dataset.value : null, keyInSolution: !!(key && key.closest('.solution')),
            options: f.tagName === 'SELECT' ? [...f.options].map(o => o.value).filter(Boolean) : []};
})"""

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
    boxes = page.evaluate(BOXES)
    assert len(boxes) >= 15, f"{practice_page}: only {len(boxes)} answer boxes"
    assert all(b["key"] is not None and b["keyInSolution"] for b in boxes), \
        f"{practice_page}: a box without its key inside a solution: {[b['id'] for b in boxes if not b['keyInSolution']]}"
    visible = page.evaluate("() => document.querySelector('.bd-article').innerText")
    leaked = []
    for b in boxes:
        if b["decimals"] is None or not re.fullmatch(r"-?[\d.e+-]+", b["key"]):
            continue
        value = float(b["key"])
        if abs(round(value, 2) - value) < 1e-9:      # 0.5, 2.25, 144000: may also be data
            continue
        if f"{value:.{b['decimals']}f}" in visible:
            leaked.append((b["id"], f"{value:.{b['decimals']}f}"))
    assert not leaked, f"{practice_page}: answers visible before the solution is opened: {leaked}"


def _verdict(page, field_id):
    return page.evaluate("""id => { const row = document.getElementById(id).parentNode;
        return {right: row.classList.contains('right'), wrong: row.classList.contains('wrong'),
                text: row.querySelector('.check-answer-verdict').textContent}; }""", field_id)


@pytest.mark.parametrize("practice_page", PRACTICE[:2])
def test_right_answer_ticks_wrong_does_not(fresh, practice_page):
    visit = fresh(practice_page)
    page = visit.page
    boxes = page.evaluate(BOXES)
    numeric = [b for b in boxes if b["tag"] == "INPUT" and re.fullmatch(r"-?[\d.e+-]+", b["key"])]
    words = [b for b in boxes if b["tag"] == "INPUT" and not re.fullmatch(r"-?[\d.e+-]+", b["key"])]
    choices = [b for b in boxes if b["tag"] == "SELECT"]
    assert numeric and choices
    for b in numeric:
        value, d = float(b["key"]), b["decimals"]
        unit = 10.0 ** -d
        field = page.locator(f"#{b['id']}")
        right = [f"{value:.{d}f}", f"{value + 0.4 * unit:.{d + 2}f}", f"{value - 0.4 * unit:.{d + 2}f}"]
        wrong = [f"{value + 0.6 * unit:.{d + 2}f}", f"{value - 0.6 * unit:.{d + 2}f}", f"{-value - 1:.{d}f}", "abc"]
        for text in right:
            field.fill(text)          # ticks at once, while typing
            v = _verdict(page, b["id"])
            assert v["right"] and "✔" in v["text"], f"{practice_page}: {b['id']}: {text!r} (key {value}) not ticked"
        for text in wrong:
            field.fill(text)
            assert not _verdict(page, b["id"])["right"], f"{practice_page}: {b['id']}: {text!r} ticked (key {value})"
            field.press("Enter")
            v = _verdict(page, b["id"])
            assert v["wrong"] and not v["right"], f"{practice_page}: {b['id']}: {text!r} not marked wrong after Enter"
            assert b["key"] not in v["text"], "the verdict shows the answer"
    for b in words:
        field = page.locator(f"#{b['id']}")
        field.fill(b["key"].upper())
        assert _verdict(page, b["id"])["right"], f"{practice_page}: {b['id']}: the word {b['key']!r} not ticked"
        field.fill("0.5")
        field.press("Enter")
        assert not _verdict(page, b["id"])["right"]
    for b in choices:
        field = page.locator(f"#{b['id']}")
        field.select_option(b["key"])
        assert _verdict(page, b["id"])["right"], f"{practice_page}: {b['id']}: the right case not ticked"
        other = next(o for o in b["options"] if o != b["key"])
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
    boxes = page.evaluate(BOXES)
    shown = [b for b in boxes if b["decimals"] is not None and re.fullmatch(r"-?[\d.e+-]+", b["key"])
             and f"{float(b['key']):.{b['decimals']}f}" in text]
    assert len(shown) >= len(boxes) // 3, f"{practice_page}: the opened solutions show few of the answers"
    assert page.locator(".bd-article .solution figure img").count() >= 3
    bare = page.evaluate("""() => [...document.querySelectorAll('.bd-article img')]
        .filter(img => (img.getAttribute('alt') || '').trim().split(/\\s+/).length < 3).map(img => img.src.slice(-30))""")
    assert not bare, f"{practice_page}: images without an alt text: {bare}"
    problems = visit.problems()
    assert not problems, f"{practice_page}: " + "; ".join(problems)
