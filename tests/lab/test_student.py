"""A student notebook in JupyterLab: type a right and a wrong answer, run the check, read the verdict.

The student notebook of Exercise 4 (``robotics1.student``) is written into
the server's temporary copy of book/ (never into the repository), opened and
run to the end (its answer cells still hold ``...``: every check says
"empty"); then the answer cell of Step 2 is typed into, as a student does
(click into the editor, select all, type), run with Shift+Enter, and the
check cell under it run the same way; its rendered output is read. Once with
the right inertia, once with a wrong one. It reuses the session's server and
browser (conftest.py) and costs a few seconds more than they do.

``ROBOTICS1_LAB_SHOTS=DIR`` also saves a screenshot of the notebook after each
verdict, for a person to look at.
"""

from __future__ import annotations

import os
import pathlib
import time

import nbformat

import lab
from lab import TIMES

NAME = "exercise4-student.ipynb"
STEP = 2

OPEN_RUN_JS = """
async (path) => {
  const app = window.jupyterapp;
  const panel = await app.commands.execute('docmanager:open', {path, factory: 'Notebook'});
  await panel.context.ready; await panel.sessionContext.ready;
  window.__r1 = window.__r1 || {panels: {}};
  window.__r1.panels[path] = panel;
  app.shell.activateById(panel.id);
  const ok = await app.commands.execute('notebook:run-all-cells', {widgetId: panel.id});
  const roles = panel.content.widgets.map(c => c.model.getMetadata('robotics1_student') || null);
  const sources = panel.content.widgets.map(c => c.model.sharedModel.getSource());
  return {ok: ok === true, id: panel.id, roles, sources};
}
"""

# the rendered output of one cell once the kernel is idle and the output is not `before`
OUTPUT_JS = """
async ({path, cell, before, timeoutMs}) => {
  const panel = window.__r1.panels[path];
  const kernel = panel.sessionContext.session.kernel;
  const node = panel.content.widgets[cell].node;
  const read = () => [...node.querySelectorAll('.jp-OutputArea-output')].map(n => n.textContent).join('\\n');
  const frame = () => new Promise(r => requestAnimationFrame(() => r()));
  const deadline = performance.now() + timeoutMs;
  while (performance.now() < deadline && (kernel.status !== 'idle' || read() === before || read() === '')) {
    await frame();
  }
  const errors = panel.content.widgets.flatMap((c, i) => c.model.type !== 'code' ? [] :
      c.model.outputs.toJSON().filter(o => o.output_type === 'error').map(o => [i, o.ename, o.evalue]));
  return {text: read(), errors, source: panel.content.widgets[cell - 1].model.sharedModel.getSource()};
}
"""


def _type_and_check(page, panel_id: str, answer_cell: int, source: str, before: str) -> dict:
    """Type ``source`` into the answer cell, run it and the check cell under it; the check's output."""
    page.evaluate("([path, i]) => { document.querySelectorAll('[data-r1-typing]').forEach(n => "
                  "n.removeAttribute('data-r1-typing')); "
                  "window.__r1.panels[path].content.widgets[i].node.setAttribute('data-r1-typing', '1'); }",
                  [NAME, answer_cell])
    editor = page.locator(f"#{panel_id} [data-r1-typing] .cm-content")
    editor.scroll_into_view_if_needed()
    editor.click()
    page.keyboard.press("Control+a")
    page.keyboard.insert_text(source)      # typed as one input (no bracket auto-closing in between)
    page.keyboard.press("Shift+Enter")     # runs the answer cell, selects the check cell
    page.keyboard.press("Shift+Enter")     # runs the check
    return page.evaluate(OUTPUT_JS, {"path": NAME, "cell": answer_cell + 1, "before": before,
                                     "timeoutMs": lab.TIMEOUT_MS})


def _shot(page, name: str) -> None:
    folder = os.environ.get("ROBOTICS1_LAB_SHOTS")
    if folder:
        pathlib.Path(folder).mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(pathlib.Path(folder) / name))


def test_a_student_notebook_says_right_and_wrong(server, page):
    from robotics1 import exam, student

    start = time.perf_counter()
    nbformat.write(student.student_chapter(lab.BOOK / "exercise4.ipynb"), str(server.root / NAME))
    opened = page.evaluate(OPEN_RUN_JS, NAME)
    assert opened["ok"], "run-all of the student notebook did not run every cell"
    check_cell = opened["sources"].index(f"check.step({STEP}, answer)")
    answer_cell = check_cell - 1
    assert opened["roles"][answer_cell] == "answer" and opened["roles"][check_cell] == "check"
    assert '"J_l": ...' in opened["sources"][answer_cell].replace("'", '"')
    empty = page.evaluate(OUTPUT_JS, {"path": NAME, "cell": check_cell, "before": None, "timeoutMs": lab.TIMEOUT_MS})
    assert empty["errors"] == [], f"errors after run-all: {empty['errors']}"
    assert "empty" in empty["text"], f"the untouched check says {empty['text']!r}"

    J_l = exam.solve("ex4", exam.exam_data("ex4"))["J_l"]
    right = _type_and_check(page, opened["id"], answer_cell, f'answer = {{"J_l": "{J_l:.3f}"}}', empty["text"])
    _shot(page, "student-right.png")
    assert right["errors"] == [], right["errors"]
    assert right["source"] == f'answer = {{"J_l": "{J_l:.3f}"}}', f"the cell holds {right['source']!r}"
    assert "✔ all right" in right["text"], f"a right answer got {right['text']!r}"

    wrong = _type_and_check(page, opened["id"], answer_cell, 'answer = {"J_l": "0.0142"}', right["text"])
    _shot(page, "student-wrong.png")
    assert wrong["errors"] == [], wrong["errors"]
    assert "not yet" in wrong["text"] and "✘ not this one" in wrong["text"], f"a wrong answer got {wrong['text']!r}"
    assert "Hint:" in wrong["text"], f"the near miss J_m n got no hint: {wrong['text']!r}"
    TIMES["student notebook: open, run, two checks [s]"] = time.perf_counter() - start


PRACTICE = "practice-seed-1-student.ipynb"

# what a reader sees in a notebook's Markdown: images (cell attachments) loaded, math typeset, no raw MyST
MARKDOWN_JS = """
async ({path, timeoutMs}) => {
  const panel = window.__r1.panels[path];
  const cells = panel.content.widgets.filter(c => c.model.type === 'markdown');
  const deadline = performance.now() + timeoutMs;
  // the image of every Markdown cell with an attachment drawn (on a busy machine the
  // rendering may come after run-all has returned)
  const withImages = cells.filter(c => Object.keys(c.model.toJSON().attachments || {}).length);
  const ready = () => withImages.every(c => c.node.querySelector('.jp-Cell-inputWrapper img'));
  while (!ready() && performance.now() < deadline) { await new Promise(r => setTimeout(r, 100)); }
  const images = cells.flatMap(c => [...c.node.querySelectorAll('.jp-Cell-inputWrapper img')]);
  await Promise.all(images.map(img => Promise.race([img.decode().catch(() => null),
      new Promise(r => setTimeout(r, Math.max(0, deadline - performance.now())))])));
  const text = node => {
    const copy = node.cloneNode(true);
    copy.querySelectorAll('.katex-mathml, mjx-assistive-mml, annotation, script, style, '
                          + '.jp-InputArea-editor, .jp-InputPrompt').forEach(n => n.remove());
    return copy.textContent;
  };
  return {
    images: images.map(img => ({loaded: img.complete && img.naturalWidth > 0,
                                 shown: img.getBoundingClientRect().width, alt: img.alt})),
    unrendered: cells.filter(c => !c.rendered).length,
    raw: cells.map(c => text(c.node.querySelector('.jp-Cell-inputWrapper')))
              .filter(t => /(```|:::)\\s*\\{[\\w-]+\\}|\\$/.test(t)).map(t => t.slice(0, 80)),
    typeset: cells.reduce((n, c) => n + c.node.querySelectorAll('.katex, mjx-container').length, 0),
  };
}
"""


def test_a_practice_student_notebook_shows_its_statements_and_figures(server, page):
    from robotics1 import student

    start = time.perf_counter()
    nbformat.write(student.student_practice(1), str(server.root / PRACTICE))
    opened = page.evaluate(OPEN_RUN_JS, PRACTICE)
    assert opened["ok"], "run-all of the practice student notebook did not run every cell"
    last_check = max(i for i, r in enumerate(opened["roles"]) if r == "check")
    out = page.evaluate(OUTPUT_JS, {"path": PRACTICE, "cell": last_check, "before": None,
                                    "timeoutMs": lab.TIMEOUT_MS})
    assert out["errors"] == [], f"errors after run-all: {out['errors']}"
    assert "empty" in out["text"]
    seen = page.evaluate(MARKDOWN_JS, {"path": PRACTICE, "timeoutMs": lab.TIMEOUT_MS})
    _shot(page, "practice-student.png")
    assert len(seen["images"]) == 2 and all(i["loaded"] and i["shown"] > 0 for i in seen["images"]), seen["images"]
    assert seen["unrendered"] == 0 and seen["raw"] == [], seen["raw"][:3]
    assert seen["typeset"] > 10, "the statements' math is not typeset"
    TIMES["practice student notebook: open, run, read [s]"] = time.perf_counter() - start
