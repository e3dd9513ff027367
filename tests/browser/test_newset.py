"""The Practice page that draws a new set in the browser (book/practice/new), offline.

Twenty sets are drawn in one page, by typing their seeds as a reader does (the
first from the page's address): each one's statements are the package's
(each specification's ``statement_of`` the data of ``robotics1.variants.draw(seed)``), typeset, and
each exercise's answers, written only once its "Answers" is opened, are what
``./run solve`` prints, with the answers' figures (the live widgets' scenes); the statements'
figures (data only) show before.
The seeds cover every edge case of Exercise 1 and every class of Exercise 5. The
"New data" button and a bad seed in the address are checked on pages of their own;
every check of the chapter pages (axe-core, legibility, no sideways scroll, ...) runs on
this page too, on the set it draws when loaded (tests/browser/test_book.py, test_page.py).
"""

from __future__ import annotations

import pytest

from robotics1 import exam, variants
from robotics1.exam import ex1, ex5

from tests import live_reference as ref

PAGE = "book/practice/new"
SEEDS = list(range(20))

# the page as a reader sees it: the seed, the address, each exercise's statement source and
# typeset state, and what its opened "Answers" shows
READ = """async () => {
    const out = {seed: document.querySelector('#r1-newset-seed').value, url: location.search,
                 status: document.querySelector('.r1-newset-status').textContent, exercises: {}};
    await MathJax.startup.promise;
    for (const place of document.querySelectorAll('.r1-newset-exercise')) {
        const p = place.querySelector('.r1-newset-statement');
        out.exercises[place.dataset.exercise] = {
            tex: p.dataset.tex,
            math: p.querySelectorAll('.math').length,
            typeset: p.querySelectorAll('.math mjx-container mjx-math').length,
            answersBefore: place.querySelectorAll('.r1-newset-answer').length,
            figuresBefore: place.querySelectorAll('.r1-newset-figure').length,
        };
    }
    return out;
}"""
# each "Answers" clicked open; what they show once written (on the toggle event, which follows)
OPEN_ANSWERS = """async () => {
    const places = [...document.querySelectorAll('.r1-newset-exercise')];
    for (const place of places) { place.querySelector('details.r1-newset-answers > summary').click(); }
    while (!places.every(p => p.querySelector('.r1-newset-answer'))) { await new Promise(r => setTimeout(r, 20)); }
    return Object.fromEntries(places.map(p => [p.dataset.exercise, {
        answers: [...p.querySelectorAll('.r1-newset-answer')].map(e => e.textContent),
        // each figure: its SVG's role and label, its caption, and whether it drew anything
        figures: [...p.querySelectorAll('.r1-newset-figure')].map(f => {
            const svg = f.querySelector('svg'), r = svg.getBoundingClientRect(), box = svg.querySelector('g').getBBox();
            return [svg.getAttribute('role'), svg.getAttribute('aria-label'), f.querySelector('figcaption').textContent,
                    r.width > 300 && r.height > 150 && box.width > 50 && box.height > 50];
        })}]));
}"""
TYPESET = """() => [...document.querySelectorAll('.r1-newset-statement .math')]
    .every(m => m.querySelector('mjx-container mjx-math'))"""


def test_twenty_sets_drawn_in_the_page_are_the_package_s(fresh):
    visit = fresh(PAGE, f"?seed={SEEDS[0]}")
    page = visit.page
    cases = set()
    for k, seed in enumerate(SEEDS):
        if k:   # a reader types the next seed and draws it
            page.fill("#r1-newset-seed", str(seed))
            page.click("button.r1-newset-draw")
            page.wait_for_function(f"() => location.search === '?seed={seed}'")
        page.wait_for_function(TYPESET)
        seen = page.evaluate(READ)
        v = variants.draw(seed)
        assert seen["seed"] == str(seed) and seen["url"] == f"?seed={seed}", seen
        assert seen["status"] == f"The set of seed {seed}: the same data as ./run variant --seed {seed}."
        for ex, spec in exam.EXERCISES.items():
            got = seen["exercises"][ex]
            assert got["tex"] == spec.statement_of(v["data"][ex]), (seed, ex)
            assert got["math"] > 0 and got["typeset"] == got["math"], (seed, ex, got)
            assert got["answersBefore"] == 0, (seed, ex)      # nothing shown before it is asked for
            # the statement's figures (the cylinder at rest, the gears: data only) before the answers
            assert got["figuresBefore"] == {"ex2": 1, "ex4": 1}.get(ex, 0), (seed, ex)
        opened = page.evaluate(OPEN_ANSWERS)
        # and the answers' figures: RF_i and RF_f, the cylinder at the end, the workspace, the robot at each target
        n_targets = len(v["data"]["ex5"]["targets"])
        assert {ex: len(o["figures"]) for ex, o in opened.items()} == {"ex1": 1, "ex2": 2, "ex3": 1, "ex4": 1,
                                                                     "ex5": n_targets}, seed
        for ex, o in opened.items():
            for k, (role, label, caption, drawn) in enumerate(o["figures"], start=1):
                assert role == "img" and label and caption == f"Fig. E{ex[-1]}.{k} — {label}." and drawn, (seed, ex, caption)
        for ex, want in ref.printed_answers(seed).items():
            assert len(opened[ex]["answers"]) == len(want), (seed, ex)
            for g, w in zip(opened[ex]["answers"], want):
                assert ref.same_text(g, w, either_pi=True, same_decimals=True) is None, (seed, ex, ref.same_text(g, w, either_pi=True, same_decimals=True))
        cases |= set(v["notes"].values())
    assert {f"edge case: {c}" for c in ex1.EDGE_CASES} <= cases
    assert set(ex5.KINDS) <= {k for n in cases if n.startswith("targets") for k in n.split(": ")[1].split(", ")}
    assert not visit.problems(), visit.problems()


def test_new_data_draws_another_set_and_puts_its_seed_in_the_address(fresh):
    visit = fresh(PAGE, "?seed=5")
    page = visit.page
    before = page.evaluate("() => document.querySelector('.r1-newset-statement').dataset.tex")
    page.click("button.r1-newset-new")
    page.wait_for_function("() => location.search !== '?seed=5'")
    seed = page.input_value("#r1-newset-seed")
    assert 0 <= int(seed) < 10 ** 6 and page.evaluate("location.search") == f"?seed={seed}"
    after = page.evaluate("() => document.querySelector('.r1-newset-statement').dataset.tex")
    assert after == exam.spec_of("ex1").statement_of(variants.draw(int(seed))["data"]["ex1"]) and after != before
    assert not visit.problems(), visit.problems()


@pytest.mark.parametrize("asked, message", [
    ("abc", 'seed: expected an integer 0 <= seed < 2**53, got "abc". A new set was drawn instead.'),
    ("9007199254740992", "seed: expected an integer 0 <= seed < 2**53 (9007199254740992), got 9007199254740992. "
                         "A new set was drawn instead.")])
def test_a_bad_seed_is_refused_with_its_reason(fresh, asked, message):
    visit = fresh(PAGE, f"?seed={asked}")
    page = visit.page
    assert page.text_content(".r1-newset-status") == message
    seed = page.input_value("#r1-newset-seed")
    assert page.evaluate("location.search") == f"?seed={seed}" and 0 <= int(seed) < 10 ** 6
    page.fill("#r1-newset-seed", "-3")
    page.click("button.r1-newset-draw")
    assert page.text_content(".r1-newset-status") == 'seed: expected an integer 0 <= seed < 2**53, got "-3".'
    assert page.evaluate("location.search") == f"?seed={seed}"      # the set shown stays
    assert not visit.problems(), visit.problems()
