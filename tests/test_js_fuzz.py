"""The page's JavaScript fuzzed in Node: never an exception, never NaN on screen.

* ``_static/check-answer.js`` (the practice pages' answer boxes): any typed
  string gives a verdict and no exception, and a number outside the
  tolerance (half a unit of the last decimal asked) is never accepted.
* The live widgets (``tools/jsgen.py``'s generated module with the runtime
  ``_ext/static/play/live.js``): for any setting of the controls within their
  ranges (on the sliders' steps, the ends included), no displayed number --
  result text, slider read-out, SVG coordinate -- is NaN or Infinity.

Both run on a stand-in DOM in Node, on cases drawn in Python from a fixed
seed (the same every run): ``FUZZ_CASES`` of them in the fixed profile, 50
times as many under ``./run fuzz`` (``HYPOTHESIS_PROFILE=fuzz``).
"""

from __future__ import annotations

import json
import math
import os
import pathlib
import random
import shutil
import subprocess

import pytest

import live_reference as ref

ROOT = pathlib.Path(__file__).resolve().parent.parent
NODE = shutil.which("node")
LONG = os.environ.get("HYPOTHESIS_PROFILE") == "fuzz"
#: Cases per fuzzed script in the fixed profile (x50 in the long one).
FUZZ_CASES = 300
CASES = FUZZ_CASES * (50 if LONG else 1)
SLACK = 1e-9   # check-answer.js's own rounding slack, relative to the tolerance

pytestmark = pytest.mark.property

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

CHECK_RUNNER = FAKE_DOM + r"""
const fs = require("fs");
const cases = JSON.parse(fs.readFileSync(0, "utf8"));
const out = [];
for (const c of cases) {
  const keyEl = new Elem("span"); keyEl.classList.add("answer-key");
  keyEl.setAttribute("data-key", "k"); keyEl.setAttribute("data-value", c.want);
  const row = new Elem("div"), field = new Elem(c.select ? "select" : "input"), verdict = new Elem("span");
  verdict.classList.add("check-answer-verdict");
  row.appendChild(field); row.appendChild(verdict);
  field.setAttribute("data-answer", c.present ? "k" : "other");
  if (c.decimals !== null) { field.setAttribute("data-decimals", c.decimals); }
  const form = new Elem("form");
  globalThis.document = { readyState: "complete", querySelectorAll(sel) {
    if (sel === ".answer-key[data-key]") { return [keyEl]; }
    if (sel === "form.check-answer [data-answer]") { return [field]; }
    if (sel === "form.check-answer") { return [form]; }
    return []; } };
  delete require.cache[require.resolve(process.argv[2])];
  let error = null;
  const verdicts = [];
  try {
    require(process.argv[2]);
    field.value = c.typed;
    field.fire("input");
    verdicts.push([verdict.textContent, row.classList.contains("right"), row.classList.contains("wrong")]);
    field.fire("keydown", { key: "Enter", preventDefault() {} });
    field.fire("change");
    verdicts.push([verdict.textContent, row.classList.contains("right"), row.classList.contains("wrong")]);
  } catch (err) { error = String(err && err.stack || err); }
  out.push({ error: error, verdicts: verdicts });
}
process.stdout.write(JSON.stringify(out));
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


# ------------------------------------------------------------------ check-answer.js
ALPHABET = "0123456789.,-+eE \u2212xa\u00a0\u2009"


def typed_strings(rng, want: float, decimals: int):
    """What a reader may type: garbage, numbers of every form, and numbers just
    inside and just outside the tolerance."""
    tol = 0.5 * 10 ** -decimals
    yield "".join(rng.choice(ALPHABET) for _ in range(rng.randint(0, 12)))
    yield rng.choice(["", " ", "-", ".", "1e", "e5", "--1", "1..2", "NaN", "Infinity", "-Infinity", "1e999",
                      "-1e999", "1e-999", "0x10", "1_000", "١٢", "½", "1/2", "pi", "none", "free", "\u22121,5"])
    for k in (0.999, 1.0, 1.001, 2.0, 1e6):
        x = want + rng.choice((1, -1)) * k * tol
        yield rng.choice((repr(x), f"{x:.{decimals + 2}f}", f"{x:.6e}", repr(x).replace(".", ",")))
    yield f"{want:.{decimals}f}"


def verdict_ok(case, res):
    """The rule: right only within the tolerance of a numeric key, or on the word itself."""
    assert res["error"] is None, res["error"]
    typed, want = case["typed"], case["want"]
    for text, right, wrong in res["verdicts"]:
        assert text in ("", "\u2714 right", "\u2718 not this one", "(no answer key on this page)"), text
        assert not (right and wrong)
        if not case["present"]:
            assert not right
        if right:
            try:
                key = float(want)
            except ValueError:
                key = None
            if key is None or case["select"]:
                assert typed.strip().lower() == want.lower(), (typed, want)
            else:
                t = typed.strip().replace("\u2212", "-").replace(",", ".")
                x = float(t)          # the page accepted it: it must be a plain number
                decimals = int(case["decimals"] or 0)
                assert abs(x - key) <= 0.5 * 10 ** -decimals * (1 + SLACK), (typed, want, decimals)


def test_check_answer_gives_a_verdict_and_never_accepts_outside_the_tolerance(tmp_path):
    rng = random.Random(23)
    cases = []
    while len(cases) < CASES:
        want = rng.choice([0.0, 1.5, -2.622022120425379, 1e300, -1e-300, 0.28400000000000003, 144000.0,
                           rng.uniform(-1e3, 1e3), rng.uniform(-1, 1) * 10 ** rng.randint(-12, 12)])
        decimals = rng.choice([0, 1, 2, 3, 4, 6, 12])
        word = rng.random() < 0.1
        for typed in typed_strings(rng, want, decimals):
            cases.append(dict(want=rng.choice(["free", "none", "regular"]) if word else repr(want),
                              decimals=None if rng.random() < 0.05 else str(decimals), typed=typed,
                              select=word and rng.random() < 0.5, present=rng.random() > 0.03))
    results = run_node(tmp_path, CHECK_RUNNER, [ROOT / "_static" / "check-answer.js"], cases)
    assert len(results) == len(cases)
    for case, res in zip(cases, results):
        verdict_ok(case, res)


# ------------------------------------------------------------------ the live widgets
def settings_of(rng, spec):
    """A value of one control: an end, the middle, or a random point of the slider's step grid."""
    if spec["kind"] == "dropdown":
        return rng.randrange(len(spec["options"]))
    lo, hi, step = spec["min"], spec["max"], spec["step"]
    k_max = int(math.floor((hi - lo) / step + 1e-9))
    k = rng.choice([0, k_max, k_max // 2, rng.randint(0, k_max)])
    return min(hi, lo + k * step)


def test_live_widgets_never_show_nan_or_infinity(tmp_path):
    rng = random.Random(2311)
    gen = tmp_path / "robotics1.js"
    gen.write_text(ref.generated(), encoding="utf-8")
    settings = []
    for name in ("ex1", "ex2", "ex3", "ex4", "ex5"):
        specs = json.loads(ref.generated().split("R1GEN.specs = ", 1)[1].split(";\n", 1)[0])[name]
        for _ in range(CASES // 5):
            settings.append((name, {key: settings_of(rng, spec) for key, spec in specs.items()}))
        settings.append((name, {key: (spec["min"] if spec["kind"] != "dropdown" else 0)
                                for key, spec in specs.items()}))
        settings.append((name, {key: (spec["max"] if spec["kind"] != "dropdown" else len(spec["options"]) - 1)
                                for key, spec in specs.items()}))
    results = run_node(tmp_path, WIDGET_RUNNER, [gen, ROOT / "_ext" / "static" / "play" / "live.js"], settings)
    failures = [(s, r) for s, r in zip(settings, results) if r.get("error") or r.get("bad")]
    assert not failures, f"{len(failures)} settings show NaN/Infinity or raise, e.g. {failures[:3]}"
