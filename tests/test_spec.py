"""The exercises' specifications (robotics1.exam.exN.SPEC) are the one source of their data,
ranges and controls: a change made there shows in every consumer."""

from __future__ import annotations

import dataclasses
import json
import pathlib

import ipywidgets
import pytest

from robotics1 import cli, exam, jsgen, variants
from robotics1.exam import ex2
from robotics1.exam.spec import Grid

ROOT = pathlib.Path(__file__).resolve().parents[1]


@pytest.fixture
def changed_ex2(monkeypatch):
    """Exercise 2's specification with one range changed (the height slider up to 2 m) and one
    datum changed (the radius: other words, another unit, drawn from a one-value grid)."""
    spec = ex2.SPEC
    controls = tuple(dataclasses.replace(c, hi=2.0) if c.name == "h" else c for c in spec.controls)
    data = tuple(dataclasses.replace(d, what="the roller's radius", unit="dm", grid=Grid(0.25, 0.25, 0.05))
                 if d.key == "r" else d for d in spec.data)
    new = dataclasses.replace(spec, controls=controls, data=data)
    monkeypatch.setattr(ex2, "SPEC", new)
    monkeypatch.setitem(exam.EXERCISES, "ex2", new)
    return new


def test_a_change_in_the_specification_reaches_every_consumer(changed_ex2, capsys):
    # the chapter's ipywidgets controls (the notebook calls SPEC.widgets: see the next test)
    controls = changed_ex2.widgets(ipywidgets)
    assert controls["h"].max == 2.0 and controls["h"].value == 0.5        # the exam's h still starts it
    # the live widget's specs, which the generated JavaScript embeds
    assert jsgen.widget_specs("ex2")["h"]["max"] == 2.0
    # a practice variant's draw, and the browser's (draw.js reads the grids from jsgen's tables)
    assert {variants.draw(seed)["data"]["ex2"]["r"] for seed in range(5)} == {"0.25"}
    assert jsgen.draw_tables()["grids"]["ex2"]["r"] == {"lo": [1, 4], "step": [1, 20], "count": 1}
    # the command line's help and its messages
    assert cli.solve_main(["--help"]) == 0
    assert "r: the roller's radius [dm], > 0" in capsys.readouterr().out
    with pytest.raises(exam.DataError, match="expected the roller's radius to be > 0"):
        exam.solve("ex2", {**exam.exam_data("ex2"), "r": "-1"})


def test_the_original_specification_is_what_the_consumers_show():
    """The same consumers, unchanged: the fixture above is what made the difference."""
    assert jsgen.widget_specs("ex2")["h"]["max"] == 1.0
    assert "r: the cylinder's radius [m], > 0" in cli.solve_help()
    assert len({variants.draw(seed)["data"]["ex2"]["r"] for seed in range(5)}) > 1


@pytest.mark.parametrize("n", range(1, 6))
def test_chapter_controls_come_from_the_specification(n):
    """Each chapter's ipywidgets cell builds its controls with its exercise's SPEC.widgets,
    and types no slider of its own (so a range is changed in one place)."""
    nb = json.loads((ROOT / "book" / f"exercise{n}.ipynb").read_text(encoding="utf-8"))
    cells = ["".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code"]
    widget_cell = next(c for c in cells if "widgets.interact(" in c)
    assert f"from robotics1.exam import ex{n} as spec" in widget_cell and "spec.SPEC.widgets(widgets" in widget_cell
    for cell in cells:
        assert not any(w in cell for w in ("FloatSlider(", "IntSlider(", "FloatLogSlider(", "Dropdown(")), cell


@pytest.mark.parametrize("exercise", list(exam.EXERCISES))
def test_every_control_starts_inside_its_range(exercise):
    spec = exam.spec_of(exercise)
    for name, start in spec.starts().items():
        c = spec.control(name)
        if start is None:           # set by the chapter (Exercise 1's angles start at its solution)
            continue
        if c.kind == "slider":
            assert c.lo <= start <= c.hi, (name, start)
        elif c.kind == "logslider":
            assert c.base ** c.lo <= start <= c.base ** c.hi, (name, start)
        else:
            assert start in [value for _, value in c.options], (name, start)


@pytest.mark.parametrize("exercise", list(exam.EXERCISES))
def test_the_exam_data_meet_the_specification(exercise):
    """The data file holds every key of each specification, and the exam's data pass its checks."""
    spec = exam.spec_of(exercise)
    targets = exam.load_data()["ex5"]["targets"] if exercise == "ex5" else {None: None}
    for target in targets:
        values = exam.exam_values(exercise, target)
        assert tuple(values) == spec.keys
        spec.check_data(values)
