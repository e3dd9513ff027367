"""The browser draws the same practice data as ``./run variant --seed N``, and solves them alike.

``_ext/static/play/draw.js`` (``R1DRAW``, with the package's tables from the generated
module) is run in Node and compared with :class:`robotics1.exam.prng.Rng` and
:func:`robotics1.variants.draw`: the generator's raw outputs and each method's draws,
the data, notes and statements (the specifications' templates filled) of 400 seeds
(every exercise's edge cases among them), the exact values of the RPPR targets on
every grid point they can take, and the errors for bad seeds.
``_ext/static/play/practice.js`` (``R1PRACTICE``, on ``live.js`` and the generated
modules) gives the answers of the first 200 variants as :func:`robotics1.exam.solve`
does, and prints them as ``./run solve`` does. One Node process answers each test's calls.
"""

from __future__ import annotations

import itertools
import math
import pathlib

import pytest
import sympy as sp

from robotics1 import variants
from robotics1.exam import ex2, ex3, ex5
from robotics1.exam.prng import SEED_LIMIT, Rng
from robotics1.models import rppr_robot as rppr

import live_reference as ref
from js_fuzz import run_node

ROOT = pathlib.Path(__file__).resolve().parent.parent
PLAY = ROOT / "_ext" / "static" / "play"
SCRIPTS = [PLAY / "live.js", PLAY / "draw.js", ROOT / "_static" / "check-answer.js", PLAY / "practice.js"]
SEEDS = range(400)
SOLVED = range(200)    # the seeds whose answers are compared (the package's exact solve is the cost)
RUNNER = r"""
const fs = require("fs");
globalThis.window = globalThis;
globalThis.document = {readyState: "complete", querySelectorAll: () => []};   // live.js finds no widget
for (const script of process.argv.slice(2)) { require(script); }
const D = window.R1DRAW;
const calls = JSON.parse(fs.readFileSync(0, "utf8"));
const out = calls.map(([fn, args]) => {
  try {
    if (fn === "u32") { const r = new D.Rng(args[0]); return {value: Array.from({length: args[1]}, () => r.nextU32())}; }
    if (fn === "methods") {
      const r = new D.Rng(args[0]);
      return {value: [r.random(), r.integers(-11, 12), r.integers(3), r.integers(0, 5, 3), r.choice(["a", "b", "c"]),
                      r.choice(["p", "q", "r", "s"], 2, false), r.choice([1, 2], 3), r.integers(0, 4294967296)]};
    }
    if (fn === "draw") { return {value: D.draw(args[0])}; }
    if (fn === "surdText") { return {value: D.surdText(args[0])}; }
    if (fn === "solve") { return {value: window.R1PRACTICE.solve(D.draw(args[0]))}; }
    if (fn === "statements") { return {value: D.statements(D.draw(args[0]))}; }
    if (fn === "formatText") {
      const v = D.draw(args[0]), a = window.R1PRACTICE.solve(v), P = window.R1PRACTICE;
      return {value: {ex1: P.formatText("ex1", a.ex1, 4), ex2: P.formatText("ex2", a.ex2, 4), ex3: P.formatText("ex3", a.ex3, 4),
                      ex4: P.formatText("ex4", a.ex4, 4),
                      ex5: a.ex5.map(t => P.formatText("ex5", t, 4))}};
    }
    if (fn === "keys") {
      const v = D.draw(args[0]), a = window.R1PRACTICE.solve(v), P = window.R1PRACTICE, out = {};
      for (const ex of ["ex1", "ex2", "ex3", "ex4", "ex5"]) { out[ex] = P.key(ex, v.data[ex], a[ex]); }
      return {value: out};
    }
    if (fn === "value") { return {value: window.R1PRACTICE.value(args[0])}; }
    throw new Error("unknown call " + fn);
  } catch (err) {
    return {error: String(err)};
  }
});
process.stdout.write(JSON.stringify(out));
"""


@pytest.fixture(scope="module")
def node(tmp_path_factory):
    """Answer a batch of calls ``[(name, args), ...]`` in one Node process: ``{"value": ...}``
    or ``{"error": message}`` per call."""
    tmp = tmp_path_factory.mktemp("draw")
    gen = tmp / "robotics1.js"
    gen.write_text(ref.generated(), encoding="utf-8")
    practice = tmp / "robotics1-practice.js"
    practice.write_text(ref.generated_practice(), encoding="utf-8")
    return lambda calls: run_node(tmp, RUNNER, [gen, practice, *SCRIPTS], calls)


SEEDS_RAW = (0, 1, 2, 7, 2 ** 32 - 1, 2 ** 32, 2 ** 32 + 1, 123456789012345, SEED_LIMIT - 1)


def _methods(seed):
    r = Rng(seed)
    return [r.random(), r.integers(-11, 12), r.integers(3), r.integers(0, 5, size=3), r.choice(["a", "b", "c"]),
            r.choice(["p", "q", "r", "s"], size=2, replace=False), r.choice([1, 2], size=3),
            r.integers(0, 2 ** 32)]


def test_generator_outputs_and_methods_agree(node):
    """The 32-bit outputs (100 per seed, across the 2**32 boundary and up to the last seed) and
    every method the exercises' draws call."""
    out = node([("u32", [s, 100]) for s in SEEDS_RAW] + [("methods", [s]) for s in SEEDS_RAW])
    n = len(SEEDS_RAW)
    for seed, got in zip(SEEDS_RAW, out[:n]):
        r = Rng(seed)
        assert got == {"value": [r.next_u32() for _ in range(100)]}, seed
    for seed, got in zip(SEEDS_RAW, out[n:]):
        assert got == {"value": _methods(seed)}, seed
    # no two seeds start alike (the high and low words do not commute: see prng's docstring)
    assert len({tuple(v["value"][:4]) for v in out[:n]}) == n


def test_same_data_and_notes_as_the_package(node):
    """400 seeds: every exercise's data (exact strings) and notes, equal; the edge cases all occur."""
    out = node([("draw", [s]) for s in SEEDS])
    notes = set()
    for seed, got in zip(SEEDS, out):
        want = variants.draw(seed)
        assert got == {"value": want}, seed
        notes |= {n for ex, n in want["notes"].items() if ex != "ex5"}
        notes |= set(want["notes"]["ex5"].split(": ")[1].split(", "))
    assert notes >= {"edge case: chi = 0", "edge case: chi = pi", "edge case: theta = pi",
                     ex2.EDGE_CASE, ex3.EDGE_CASE, *ex5.KINDS}


def test_rppr_targets_written_as_sympy_writes_them(node):
    """Every value a target on or inside the singular cylinder can take (each L of the grid, each
    orientation, direction and fraction drawn), printed as ``str(sympy.nsimplify(...))``."""
    D, grid = ex5.DRAW, ex5.SPEC.datum("L").grid
    Ls = [sp.Rational(str(grid.lo)) + k * sp.Rational(str(grid.step)) for k in range(grid.count())]
    radii = {rppr.ws1_radius(sp.pi * a / D["alpha_step"], L) * sp.Rational(f, D["fifths"][1])
             for L, a, f in itertools.product(Ls, range(*D["alpha"]), range(D["fifths"][1] + 1))}
    trigs = {trig(sp.pi * t / D["turn_step"]) for t in range(*D["turn"]) for trig in (sp.cos, sp.sin)}
    values = sorted({sp.nsimplify(c * t) for c in radii for t in trigs}, key=str)
    assert len(values) > 150
    calls = []
    for v in values:
        coeff, rest = v.as_coeff_Mul()
        calls.append(("surdText", [[int(sp.Rational(coeff).p), int(sp.Rational(coeff).q), int(rest ** 2)]]))
    assert [r["value"] for r in node(calls)] == [str(v) for v in values]


@pytest.mark.parametrize("seed", [-1, SEED_LIMIT, 0.5])
def test_bad_seeds_refused_alike(node, seed):
    (got,) = node([("draw", [seed])])
    with pytest.raises(ValueError) as err:
        Rng(seed)
    assert got["error"] == f"RangeError: {err.value}"


def _close(got, want, where, tol=1e-9, angles=False):
    """Equal structures, numbers to ``tol`` (absolute, relative above 1); with ``angles``, modulo
    2 pi (atan2 may give pi on one side and -pi on the other, at a rounding's distance)."""
    if want is None or isinstance(want, str):
        assert got == want, (where, got, want)
    elif isinstance(want, dict):
        assert isinstance(got, dict) and set(got) == set(want), (where, got, want)
        for k in want:
            _close(got[k], want[k], f"{where}.{k}", tol, angles)
    elif isinstance(want, (list, tuple)):
        assert isinstance(got, list) and len(got) == len(want), (where, got, want)
        for k, (g, w) in enumerate(zip(got, want)):
            _close(g, w, f"{where}[{k}]", tol, angles)
    else:
        diff = math.remainder(got - want, 2 * math.pi) if angles else got - want
        assert abs(diff) <= tol * max(1.0, abs(want)), (where, got, want)


def test_same_answers_as_the_package(node):
    """200 variants solved in the browser: every answer of the five exercises as
    robotics1.exam.solve gives it (the cases, the encoder's counts exactly; numbers to 1e-9),
    every case of Exercises 1 and 5 among them."""
    out = node([("solve", [s]) for s in SOLVED])
    kinds = set()
    for seed, got in zip(SOLVED, out):
        assert "error" not in got, (seed, got)
        got = got["value"]
        data, package = ref.variant_answers(seed)
        ex1 = dict(package["ex1"])
        for angles in ("solutions", "fixed"):       # YXY angles: modulo 2 pi
            _close(got["ex1"].pop(angles, None), ex1.pop(angles, None), f"seed {seed} ex1.{angles}", angles=True)
        _close(got["ex1"], ex1, f"seed {seed} ex1")
        for ex in ("ex2", "ex3", "ex4"):
            _close(got[ex], package[ex], f"seed {seed} {ex}")
        assert (got["ex4"]["N"], got["ex4"]["N_e"]) == (package["ex4"]["N"], package["ex4"]["N_e"])
        for k, want in enumerate(package["ex5"]):
            where = f"seed {seed} ex5[{k}]"
            _close(got["ex5"][k]["kind"], want["kind"], where)
            _close(got["ex5"][k]["margin"], want["margin"], where)
            for q, w in zip(got["ex5"][k]["solutions"], want["solutions"]):   # q1 and q4 are angles
                _close([q[0], q[3]], [w[0], w[3]], where, angles=True)
                _close([q[1], q[2]], [w[1], w[2]], where)
            assert len(got["ex5"][k]["solutions"]) == len(want["solutions"]), where
            _close(got["ex5"][k]["fixed"], want["fixed"], where)
        kinds |= {("ex1", ex1["kind"])} | {("ex5", a["kind"]) for a in got["ex5"]}
    assert kinds == {("ex1", "regular"), ("ex1", "singular")} | {("ex5", k) for k in ex5.KINDS}


@pytest.mark.parametrize("text, value", [("7*pi/12", 7 * math.pi / 12), ("-sqrt(3)/4", -math.sqrt(3) / 4),
                                         ("3/2", 1.5), ("0.35", 0.35), ("-pi", -math.pi), ("0", 0.0)])
def test_data_read_as_their_values(node, text, value):
    assert node([("value", [text])]) == [{"value": pytest.approx(value, rel=1e-15)}]


def test_a_form_the_variants_never_draw_is_refused(node):
    (got,) = node([("value", ["pi**2"])])
    assert got["error"] == 'Error: value: expected a number, k*pi/n or k*sqrt(m)/n, got "pi**2".'


def test_same_statements_as_the_package(node):
    """400 seeds: each exercise's statement (its template filled with the data in LaTeX) as
    the specification's ``statement_of`` writes it, character for character."""
    out = node([("statements", [s]) for s in SEEDS])
    for seed, got in zip(SEEDS, out):
        data = variants.draw(seed)["data"]
        assert got == {"value": {ex: spec.statement_of(data[ex]) for ex, spec in variants.exam.EXERCISES.items()}}, seed


def test_answers_printed_as_robotics1_solve_prints_them(node):
    """200 seeds: the page's text of the answers of the five exercises is what
    ``./run solve`` prints at 4 decimals (robotics1.exam.format_text; Exercise 5 without the
    package's diagnostics, ``margin`` and ``reason``, which the page does not print), to one unit
    of the last decimal (a tie such as 0.12375 rounds either way from two routes' doubles) and
    either sign of pi (``live_reference.same_text``)."""
    out = node([("formatText", [s]) for s in SOLVED])
    for seed, got in zip(SOLVED, out):
        want = ref.printed_answers(seed)
        got = got["value"]
        for ex in ("ex1", "ex2", "ex3", "ex4"):
            assert ref.same_text(got[ex], want[ex][0], either_pi=True, same_decimals=True) is None, (seed, ex)
        for k, (g, w) in enumerate(zip(got["ex5"], want["ex5"], strict=True)):
            assert ref.same_text(g, w, either_pi=True, same_decimals=True) is None, (seed, k)



def _same_key(got, want, where):
    """Two answer keys alike: the same groups, boxes, words, hints and tolerances; the values
    of their conditions to 1e-9 (relative, and modulo 2 pi for an angle)."""
    assert got.keys() == want.keys(), where
    assert got["marks"] == want["marks"] and got["exercise"] == want["exercise"], where
    assert [g["name"] for g in got["groups"]] == [g["name"] for g in want["groups"]], where
    for g, w in zip(got["groups"], want["groups"]):
        at = f"{where} {w['name']}"
        assert {k: g[k] for k in ("title", "symbol", "boxes")} == {k: w[k] for k in ("title", "symbol", "boxes")}, at
        assert g["tols"] == w["tols"], at
        for part in ("right", "misses"):
            assert len(g[part]) == len(w[part]), (at, part, len(g[part]), len(w[part]))
        alts = [(a, b) for a, b in zip(g["right"], w["right"])]
        alts += [(a["conditions"], b["conditions"]) for a, b in zip(g["misses"], w["misses"])]
        assert [m["hint"] for m in g["misses"]] == [m["hint"] for m in w["misses"]], at
        for a, b in alts:
            assert len(a) == len(b), at
            for c, d in zip(a, b):
                assert [c["terms"], c.get("angle"), c.get("tol"), c.get("period")] == \
                    [d["terms"], d.get("angle"), d.get("tol"), d.get("period")], (at, c, d)
                if isinstance(d["value"], str):
                    assert c["value"] == d["value"], (at, c, d)
                elif d.get("period"):                 # a "degrees" near miss: q1 = pi may come as -pi
                    assert abs(math.remainder(c["value"] - d["value"], d["period"])) <= 1e-9 * max(1, abs(d["value"])), (at, c, d)
                else:
                    _close(c["value"], d["value"], at, angles=bool(d.get("angle")))


def test_same_answer_keys_as_the_package(node):
    """200 variants' answer keys built in the browser (``R1PRACTICE.key``) are the package's
    (``robotics1.exam.grading.answer_key``): every group, box, tolerance, right alternative and
    near miss with its hint, in the same order, the values to 1e-9; both cases of Exercise 1 and
    every case of Exercise 5 among them."""
    out = node([("keys", [s]) for s in SOLVED])
    for seed, got in zip(SOLVED, out):
        assert "error" not in got, (seed, got)
        for ex, want in ref.variant_keys(seed).items():
            _same_key(got["value"][ex], want.to_json(), f"seed {seed} {ex}")
