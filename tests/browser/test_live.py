"""The live Play widgets in the built book: every displayed number is the package's.

Each chapter's Play section has a widget computed in the browser by the
JavaScript that ``robotics1.jsgen`` generates from the package's sympy
expressions (``_ext/robotics1_live.py`` places it). Here, in the built book
opened from disk with the network blocked, every control of every widget is
set to seeded random values (at least 50 each, with the singular and
no-solution cases of Exercises 1 and 5), and every result line the widget
shows is compared, to its printed digits, with the Python package's answer
for the very values the controls hold. Also: the controls work from the
keyboard, carry visible labels (the notebook's own), the widget starts away
from the exam's data, and the static stand-in figure is still there.
"""

from __future__ import annotations

import math
import pathlib
import re

import numpy as np
import pytest

from tests import live_reference as ref
from tools.book_pages import open_all_solutions, open_page

ROOT = pathlib.Path(__file__).resolve().parents[2]

WIDGETS = [f"ex{n}" for n in range(1, 6)]
SAMPLES = 50            # random settings of all the controls at once, per widget


def page_of(widget: str) -> str:
    return f"book/exercise{widget[2:]}"


@pytest.fixture(scope="module")
def widget_page(context, book):
    """One page per widget, opened once for this file (the tests here move its
    controls; the other files' shared pages are left alone). The tests of a
    widget run in this file's order: the start values are read first."""
    opened = {}

    def get(widget):
        if widget not in opened:
            opened[widget] = open_page(context, book, page_of(widget))
        opened[widget].page.bring_to_front()
        return opened[widget]

    yield get
    for visit in opened.values():
        visit.page.close()


READ = """(w) => {
    const widget = window.R1Live && window.R1Live.widgets[w];
    if (!widget) { return null; }
    const values = {};
    for (const k in widget.controls) { values[k] = widget.controls[k].value(); }
    const shown = {};
    document.querySelectorAll(`.r1-live[data-widget="${w}"] [data-r1]`).forEach(e => { shown[e.dataset.r1] = e.textContent; });
    return { values: values, shown: shown };
}"""
SET = """([w, settings]) => {
    const widget = window.R1Live.widgets[w];
    for (const k in settings) {
        const input = widget.controls[k].input;
        input.value = String(settings[k]);
        input.dispatchEvent(new Event("input", { bubbles: true }));
    }
}"""
# Each setting in turn (SET), and what the widget then shows (READ): one call for them all
# (the widget redraws in its input handler, at once).
SET_AND_READ_EACH = f"""([w, list]) => list.map(settings => {{ ({SET})([w, settings]); return ({READ})(w); }})"""


def controls_of(page, widget):
    return page.evaluate("""(w) => {
        const out = {};
        const c = window.R1Live.widgets[w].controls;
        for (const k in c) {
            const i = c[k].input;
            out[k] = i.tagName === "SELECT" ? { options: i.options.length }
                                            : { min: +i.min, max: +i.max, step: +i.step };
        }
        return out;
    }""", widget)


def check_shown(widget, state) -> list[str]:
    """What differs between the widget's result lines and the package's."""
    values = dict(state["values"])
    if "convention" in values:
        values["convention"] = tuple(values["convention"])
    want = ref.expected(widget, values)
    problems = []
    for key, text in want.items():
        shown = state["shown"].get(key)
        if shown is None:
            problems.append(f"{widget}: no result line {key!r} (values {values})")
            continue
        diff = ref.same_text(shown, text)
        if diff:
            problems.append(f"{widget} {key} at {values}: {diff}")
    return problems


def random_settings(rng, controls) -> dict:
    out = {}
    for key, c in controls.items():
        if "options" in c:
            out[key] = int(rng.integers(c["options"]))
        else:
            n = int(round((c["max"] - c["min"]) / c["step"]))
            out[key] = repr(c["min"] + int(rng.integers(n + 1)) * c["step"])
    return out


def special_settings(widget, controls) -> list[dict]:
    """The singular and no-solution cases the sliders can reach."""
    def at(key, value):
        c = controls[key]
        return repr(c["min"] + round((value - c["min"]) / c["step"]) * c["step"])

    if widget == "ex1":
        cases = []
        specs = ref.specs("ex1")["convention"]["options"]
        for k, (_, (seq, _axes)) in enumerate(specs):
            singular = (0.0, math.pi, -math.pi) if seq[0] == seq[2] else (math.pi / 2, -math.pi / 2)
            for mid in singular:
                cases.append({"convention": k, "a1": at("a1", 0.7), "a2": at("a2", mid), "a3": at("a3", -1.2)})
        # axis-angle's singular cases: R = I (theta = 0) and a half turn (theta = pi)
        cases.append({"convention": 0, "a1": at("a1", 0), "a2": at("a2", 0), "a3": at("a3", 0)})
        cases.append({"convention": 0, "a1": at("a1", math.pi), "a2": at("a2", 0), "a3": at("a3", 0)})
        return cases
    if widget == "ex5":
        return [
            {"p_x": at("p_x", 0), "p_y": at("p_y", 0), "p_z": at("p_z", 3), "alpha_d": at("alpha_d", math.pi / 2),
             "L_len": at("L_len", 1.5)},                                              # singular-infinite
            {"p_x": at("p_x", 0), "p_y": at("p_y", 0), "p_z": at("p_z", 1), "alpha_d": at("alpha_d", -math.pi / 2),
             "L_len": at("L_len", 2.0)},                                              # singular-infinite
            {"p_x": at("p_x", 0), "p_y": at("p_y", 1.5), "p_z": at("p_z", 4), "alpha_d": at("alpha_d", 0),
             "L_len": at("L_len", 1.5)},                                              # singular-single
            {"p_x": at("p_x", -2), "p_y": at("p_y", 0), "p_z": at("p_z", 1), "alpha_d": at("alpha_d", math.pi),
             "L_len": at("L_len", 2.0)},                                              # singular-single
            {"p_x": at("p_x", 1), "p_y": at("p_y", 1), "p_z": at("p_z", 2), "alpha_d": at("alpha_d", 0),
             "L_len": at("L_len", 1.5)},                                              # none
            {"p_x": at("p_x", 0.3), "p_y": at("p_y", -0.2), "p_z": at("p_z", 2), "alpha_d": at("alpha_d", 0.5),
             "L_len": at("L_len", 2.5)},                                              # none
        ]
    if widget == "ex3":   # limits too close: no workspace drawn, as the package refuses it
        return [{"q1_min": at("q1_min", 1.0), "q1_max": at("q1_max", 1.5), "L_": at("L_", 0.5)}]
    return []


@pytest.mark.parametrize("widget", WIDGETS)
def test_widget_starts_away_from_the_exams_data(widget_page, widget):
    """Try first: at load the widget does not show the case of the notebook's
    sliders (the exam's data), so no exam answer is on screen before the reader tries."""
    page = widget_page(widget).page
    specs = ref.specs(widget)
    start = page.evaluate(READ, widget)["values"]
    nb = {k: s["notebook_value"] for k, s in specs.items() if "notebook_value" in s}
    if not nb:
        pytest.skip(f"{widget}: the notebook's sliders start at no number")
    assert any(not np.allclose(start[k], v) if not isinstance(v, list) else start[k] != v for k, v in nb.items()), \
        f"{widget} starts at the notebook's (exam's) data {nb}"


@pytest.mark.parametrize("widget", WIDGETS)
def test_every_displayed_number_is_the_packages(widget_page, widget):
    visit = widget_page(widget)
    page = visit.page
    assert page.evaluate(READ, widget) is not None, f"{widget}: the live widget did not start"
    controls = controls_of(page, widget)
    rng = np.random.default_rng(1400 + int(widget[2:]))
    problems, kinds, axis_cases = [], set(), set()
    settings = [random_settings(rng, controls) for _ in range(SAMPLES)] + special_settings(widget, controls)
    for state in page.evaluate(SET_AND_READ_EACH, [widget, settings]):
        problems += check_shown(widget, state)
        if widget == "ex5":
            kinds.add(state["shown"]["kind"])
        if widget == "ex1":
            kinds.add(re.search(r": (regular|singular)", state["shown"]["inverse"]).group(1))
            axis_cases.add(re.search(r"^(regular|singular: theta = 0|singular: theta = pi)",
                                     state["shown"]["axis_angle"]).group(1).replace("singular: theta = ", "theta="))
    assert not problems, f"{len(problems)} of {len(settings)} settings differ:\n" + "\n".join(problems[:10])
    if widget == "ex5":
        assert kinds == {"regular", "singular-infinite", "singular-single", "none"}, kinds
    if widget == "ex1":
        assert kinds == {"regular", "singular"}, kinds
        assert {"theta=0", "theta=pi"} <= axis_cases, axis_cases
    assert not visit.problems(), "; ".join(visit.problems())


# Each gear's label in the gears' figure: [name, under its gear, joined to it by a leader line]
GEAR_LABELS = """(w) => {
    const svg = document.querySelector(`.r1-live[data-widget="${w}"] svg.r1-figure`);
    const gears = [...svg.querySelectorAll('circle.r1-gear')], labels = [...svg.querySelectorAll('text.r1-label')];
    const lines = [...svg.querySelectorAll('line.r1-leader')].map(l => ['x1', 'y1', 'x2'].map(a => +l.getAttribute(a)));
    return gears.map((g, k) => {
        const cx = +g.getAttribute('cx'), cy = +g.getAttribute('cy'), r = +g.getAttribute('r'), x = +labels[k].getAttribute('x');
        return [labels[k].textContent, Math.abs(x - cx) <= r,
                lines.some(([x1, y1, x2]) => Math.abs(x1 - cx) < 0.2 && Math.abs(y1 - cy - r) < 0.2 && Math.abs(x2 - x) < 0.2)];
    });
}"""


def test_gear_labels_name_their_gears(widget_page):
    """In the gears' figure, each gear's label (motor, middle, link) sits under that gear or is
    joined to it by a leader line, whatever the radii (50 random settings of the sliders, and the
    smallest motor gear beside the largest middle one)."""
    page = widget_page("ex4").page
    controls = controls_of(page, "ex4")
    rng = np.random.default_rng(1404)
    settings = [random_settings(rng, controls) for _ in range(SAMPLES)]
    settings.append({"r_m": repr(controls["r_m"]["min"]), "r_e": repr(controls["r_e"]["max"]),
                     "r_l": repr(controls["r_l"]["min"])})
    bad = []
    for s in settings:
        page.evaluate(SET, ["ex4", s])
        for name, under, joined in page.evaluate(GEAR_LABELS, "ex4"):
            if not (under or joined):
                bad.append(f"{name!r} at {s}")
    assert not bad, f"{len(bad)} gear labels neither under their gear nor joined to it: " + "; ".join(bad[:5])


@pytest.mark.parametrize("widget", WIDGETS)
def test_keyboard_operates_every_control(widget_page, widget):
    """Tab to a control, an arrow key moves it one step, and the results follow."""
    page = widget_page(widget).page
    open_all_solutions(page)   # a Play section may sit in a closed solution: the reader opens it first
    keys = list(controls_of(page, widget))
    for key in keys:
        sel = f"#r1-{widget}-{key}"
        page.focus(sel)
        assert page.evaluate("(s) => document.activeElement === document.querySelector(s)", sel), key
        before = page.eval_on_selector(sel, "e => e.value")
        at_end = page.eval_on_selector(sel, """e => e.tagName === 'SELECT' ? e.selectedIndex === e.options.length - 1
                                                  : +e.value >= +e.max - 1e-9 * +e.step""")
        is_select = page.eval_on_selector(sel, "e => e.tagName === 'SELECT'")
        back, forward = ("ArrowUp", "ArrowDown") if is_select else ("ArrowLeft", "ArrowRight")
        page.keyboard.press(back if at_end else forward)
        after = page.eval_on_selector(sel, "e => e.value")
        assert after != before, f"{widget} {key}: the arrow key did not move the control"
        problems = check_shown(widget, page.evaluate(READ, widget))
        assert not problems, problems


@pytest.mark.parametrize("widget", WIDGETS)
def test_controls_have_the_notebooks_visible_labels(widget_page, widget):
    page = widget_page(widget).page
    specs = ref.specs(widget)
    labels = page.evaluate("""(w) => [...document.querySelectorAll(`.r1-live[data-widget="${w}"] input, .r1-live[data-widget="${w}"] select`)]
        .map(i => { const l = document.querySelector(`label[for="${i.id}"]`);
                    const r = l && l.getBoundingClientRect();
                    return [i.id, l ? l.textContent : null, !!r && r.width > 0 && r.height > 0]; })""", widget)
    assert [lab for _, lab, _ in labels] == [s["label"] for s in specs.values()]
    assert all(visible for _, _, visible in labels), labels
    figure = page.evaluate("""(w) => { const s = document.querySelector(`.r1-live[data-widget="${w}"] svg`);
        return s && [s.getAttribute('role'), s.getAttribute('aria-label')]; }""", widget)
    assert figure and figure[0] == "img" and figure[1], figure


@pytest.mark.parametrize("widget", WIDGETS)
def test_static_stand_in_follows_the_widget(book, widget):
    """The pre-rendered figure stays, after the widget, for readers without JavaScript."""
    html = (book / f"{page_of(widget)}.html").read_text(encoding="utf-8")
    at = html.index(f'data-widget="{widget}"')
    assert "<img" in html[at:], f"{widget}: no figure after the live widget"
    assert html.count('class="r1-live"') == 1
