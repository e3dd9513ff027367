"""The Practice page that draws a new set in the browser (book/practice/new), offline.

Twenty sets are drawn in one page, by typing their seeds as a reader does (the
first from the page's address): each one's statements are the package's
(each specification's ``statement_of`` the data of ``robotics1.variants.draw(seed)``), typeset, and
each exercise's solution, written only once it is opened and then one step at a time, is
what ``./run solve`` prints, with the answers' figures (the live widgets' scenes); the statements'
figures (data only) show before. In the same twenty sets every exercise's answer boxes take
every right alternative and refuse every near miss with its hint, as the package grades them
(the set's key built in the page, ``R1PRACTICE.key``).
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
# each solution clicked open, then its "Next step" until every step shows; what each step showed
# when it came (one step at a time), and the figures once all are shown
OPEN_ANSWERS = """async () => {
    const places = [...document.querySelectorAll('.r1-newset-exercise')];
    const steps = {};
    for (const place of places) {
        place.querySelector('details.r1-newset-answers > summary').click();
        while (!place.querySelector('.r1-newset-step')) { await new Promise(r => setTimeout(r, 20)); }
        const counts = [place.querySelectorAll('.r1-newset-step').length];
        for (let b; (b = place.querySelector('.r1-newset-next'));) {
            b.click();
            counts.push(place.querySelectorAll('.r1-newset-step').length);
        }
        steps[place.dataset.exercise] = counts;
    }
    // the captions' math typeset (written after the page's first typesetting)
    const untypeset = () => [...document.querySelectorAll('.r1-newset-figure figcaption .math')].filter(m => !m.querySelector('mjx-container'));
    for (let t = 0; untypeset().length && t < 250; t++) { await new Promise(r => setTimeout(r, 20)); }
    return Object.fromEntries(places.map(p => [p.dataset.exercise, {
        steps: steps[p.dataset.exercise],
        titles: [...p.querySelectorAll('.r1-newset-step-title')].map(e => e.textContent),
        answers: [...p.querySelectorAll('.r1-newset-answer')].map(e => e.textContent),
        // each figure: its SVG's role and label, its caption, and whether it drew anything
        figures: [...p.querySelectorAll('.r1-newset-figure')].map(f => {
            const svg = f.querySelector('svg'), r = svg.getBoundingClientRect(), box = svg.querySelector('g').getBBox();
            return [svg.getAttribute('role'), svg.getAttribute('aria-label'), f.querySelector('figcaption').dataset.tex,
                    r.width > 300 && r.height > 150 && box.width > 50 && box.height > 50,
                    [...f.querySelectorAll('figcaption .math')].every(m => m.querySelector('mjx-container'))];
        })}]));
}"""
TYPESET = """() => [...document.querySelectorAll('.r1-newset-statement .math')]
    .every(m => m.querySelector('mjx-container mjx-math'))"""


def test_twenty_sets_drawn_in_the_page_are_the_package_s(fresh):
    """Twenty sets drawn in one page (typed seeds, as a reader does): their statements, figures
    and solutions (above), and each exercise's answer boxes: every right alternative (both YXY
    triples in either order, a singular family, either branch, "free" or "none"), every near
    miss (with the hint that names the step) and garbage, each verdict, hint and box mark the
    package's (grade_group on the package's key of the same data)."""
    import random

    from tests.browser.boxes import check_hint_typeset, check_through_boxes

    visit = fresh(PAGE, f"?seed={SEEDS[0]}")
    page = visit.page
    cases = set()
    rng = random.Random(21)
    verdicts = {"right": 0, "hint": 0}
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
            for k, (role, label, caption, drawn, typeset) in enumerate(o["figures"], start=1):
                # the caption's math typeset; the SVG's label is its text without the TeX marks
                assert role == "img" and label and drawn and typeset, (seed, ex, caption)
                assert caption.startswith(f"Fig. E{ex[-1]}.{k} — ") and caption.endswith("."), (seed, ex, caption)
                assert caption.replace("$", "").replace("\\", "") == f"Fig. E{ex[-1]}.{k} — {label}.", (seed, ex, caption)
        for ex, want in ref.printed_answers(seed).items():
            # one step at a time: the first when opened, one more per "Next step"
            n = len(opened[ex]["titles"])
            assert opened[ex]["steps"] == list(range(1, n + 1)), (seed, ex, opened[ex]["steps"])
            assert [t.split(":")[0] for t in opened[ex]["titles"]] == [f"Step {k} of {n}" for k in range(1, n + 1)]
            # the steps together are what ./run solve prints (Exercise 5: a step per target)
            got = opened[ex]["answers"] if ex == "ex5" else ["\n".join(opened[ex]["answers"])]
            assert len(got) == len(want), (seed, ex)
            for g, w in zip(got, want):
                assert ref.same_text(g, w, either_pi=True, same_decimals=True) is None, (seed, ex, ref.same_text(g, w, either_pi=True, same_decimals=True))
        cases |= set(v["notes"].values())
        for ex, key in ref.variant_keys(seed).items():
            got = check_through_boxes(page, f"n-{ex}", key, rng, f"seed {seed}")
            verdicts = {n: verdicts[n] + got[n] for n in verdicts}
    assert verdicts["right"] >= 20 * 12 and verdicts["hint"] >= 20 * 30, verdicts
    check_hint_typeset(page, "n-ex1", ref.variant_keys(SEEDS[-1])["ex1"])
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

