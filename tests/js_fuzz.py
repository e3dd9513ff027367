"""Fuzzing the page's JavaScript in Node (shared by tests/test_js_fuzz.py and tests/test_jsgen.py).

* ``_static/check-answer.js`` (the practice pages' answer boxes): any typed
  string gives a verdict and no exception, the package's verdict
  (``robotics1.exam.grading``), and a number outside the tolerance (half a
  unit of the last decimal asked) is never accepted.
* The live widgets (``robotics1.jsgen``'s generated module with the runtime
  ``_ext/static/play/live.js``): for any setting of the controls within their
  ranges (on the sliders' steps, the ends included), no displayed number --
  result text, slider read-out, SVG coordinate -- is NaN or Infinity.

Both run on a stand-in DOM in Node, on cases drawn in Python from a fixed
seed (the same every run): ``FUZZ_CASES`` typed strings and ``WIDGET_CASES``
control settings in the fixed profile, 50 times as many under ``./run fuzz``
(``HYPOTHESIS_PROFILE=fuzz``).
"""

from __future__ import annotations

import json
import math
import os
import pathlib
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
NODE = shutil.which("node")
LONG = os.environ.get("HYPOTHESIS_PROFILE") == "fuzz"
#: Cases per fuzzed script in the fixed profile (x50 in the long one).
FUZZ_CASES = 300
CASES = FUZZ_CASES * (50 if LONG else 1)
#: Control settings of the live widgets (each an update of one widget): 100 in
#: the fixed profile, 50 times as many in the long one.
WIDGET_CASES = 100 * (50 if LONG else 1)
SLACK = 1e-9   # the answer checks' rounding slack, relative to the tolerance (robotics1.exam.grading.SLACK)

# A stand-in DOM: elements with attributes, children, text, listeners and classes.
FAKE_DOM = r"""
function Elem(tag) {
  this.tagName = tag.toUpperCase(); this.attrs = {}; this.children = []; this.listeners = {};
  this.parentNode = null; this._text = ""; this.value = ""; this.dataset = {};
  const cls = new Set(), self = this;
  this.classList = { add: (...c) => c.forEach(x => cls.add(x)), remove: (...c) => c.forEach(x => cls.delete(x)),
    contains: c => cls.has(c) || (self.attrs["class"] || "").split(/\s+/).includes(c) };
}
Elem.prototype.setAttribute = function (k, v) { this.attrs[k] = String(v); };
Elem.prototype.getAttribute = function (k) { return k in this.attrs ? this.attrs[k] : null; };
Elem.prototype.appendChild = function (c) { c.parentNode = this; this.children.push(c); return c; };
Elem.prototype.remove = function () { if (this.parentNode) { const s = this.parentNode.children;
  s.splice(s.indexOf(this), 1); } };
Elem.prototype.addEventListener = function (t, f) { (this.listeners[t] = this.listeners[t] || []).push(f); };
Elem.prototype.fire = function (t, ev) { (this.listeners[t] || []).forEach(f => f(ev || { key: "",
  preventDefault() {} })); };
Elem.prototype.setPointerCapture = function () {};
Object.defineProperty(Elem.prototype, "textContent", {
  get() { return this._text + this.children.map(c => c.textContent).join(""); },
  set(v) { this._text = String(v); this.children = []; } });
Elem.prototype.walk = function (f) { f(this); this.children.forEach(c => c.walk(f)); };
Elem.prototype.querySelectorAll = function (sel) { const hits = [];   // ".class" selectors only
  this.walk(e => { if (e !== this && sel.startsWith(".") && e.classList.contains(sel.slice(1))) { hits.push(e); } });
  return hits; };
Elem.prototype.querySelector = function (sel) { return this.querySelectorAll(sel)[0] || null; };
"""

# check-answer.js's grading function on cases of one-box groups (its module.exports, no DOM)
CHECK_RUNNER = r"""
const fs = require("fs");
const api = require(process.argv[2]);
const cases = JSON.parse(fs.readFileSync(0, "utf8"));
process.stdout.write(JSON.stringify(cases.map(c => api.gradeGroup(c.group, c.typed))));
"""

WIDGET_RUNNER = FAKE_DOM + r"""
const fs = require("fs");
const settings = JSON.parse(fs.readFileSync(0, "utf8"));
globalThis.window = globalThis;
const roots = ["ex1", "ex2", "ex3", "ex4", "ex5"].map(name => {
  const root = new Elem("div"); root.classList.add("r1-live"); root.dataset.widget = name;
  const note = new Elem("p"); note.classList.add("r1-live-note"); root.appendChild(note);
  return root; });
globalThis.document = { readyState: "complete",
  querySelectorAll: sel => sel === ".r1-live[data-widget]" ? roots : [],
  createElement: t => new Elem(t), createElementNS: (ns, t) => new Elem(t) };
require(process.argv[2]);
require(process.argv[3]);
function shown(root) {            // every text and attribute the page would show or draw
  const parts = [];
  root.walk(e => { parts.push(e._text); for (const k in e.attrs) { parts.push(k + "=" + e.attrs[k]); } });
  return parts.join("\n");
}
const out = settings.map(([name, values]) => {
  const w = window.R1Live.widgets[name];
  try {
    for (const key in values) { w.controls[key].input.value = String(values[key]); w.controls[key].show(); }
    w.update();
    const text = shown(roots[["ex1", "ex2", "ex3", "ex4", "ex5"].indexOf(name)]);
    const bad = text.split("\n").filter(t => /NaN|Infinity/.test(t));
    return { bad: bad.slice(0, 3) };
  } catch (err) { return { error: String(err && err.stack || err) }; }
});
process.stdout.write(JSON.stringify(out));
"""


def run_node(tmp_path, runner, args, cases):
    if NODE is None:
        pytest.fail("Expected node (./run installs Debian's npm, which brings it), got none on PATH.")
    script = tmp_path / "runner.js"
    script.write_text(runner, encoding="utf-8")
    done = subprocess.run([NODE, str(script), *map(str, args)], input=json.dumps(cases), capture_output=True,
                          text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads(done.stdout)


def settings_of(rng, spec):
    """A value of one control: an end, the middle, or a random point of the slider's step grid."""
    if spec["kind"] == "dropdown":
        return rng.randrange(len(spec["options"]))
    lo, hi, step = spec["min"], spec["max"], spec["step"]
    k_max = int(math.floor((hi - lo) / step + 1e-9))
    k = rng.choice([0, k_max, k_max // 2, rng.randint(0, k_max)])
    return min(hi, lo + k * step)
