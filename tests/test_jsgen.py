"""The generated JavaScript of the live widgets, evaluated in Node, equals the package.

``robotics1.jsgen`` prints the package's sympy expressions as JavaScript;
``_ext/static/play/live.js`` adds the branch choice of the classified
inverse problems. Both are loaded into Node (a stand-in ``window`` and
``document``), called on seeded random data (including the singular and
no-solution cases), and compared with the package called on the same data.
"""

from __future__ import annotations

import functools
import json
import math
import pathlib
import random
import shutil
import subprocess

import numpy as np
import pytest

from robotics1 import rotations
from robotics1.models import gear_train, ppr_robot, rolling_cylinder
from robotics1.models import rppr_robot as rppr

import js_fuzz
import live_reference as ref
from robotics1.exam.ex3 import EXAM_Q3

Q3 = tuple(float(q) for q in EXAM_Q3)   # the live widget's range of q3: the exam's

ROOT = pathlib.Path(__file__).resolve().parent.parent
LIVE_JS = ROOT / "_ext" / "static" / "play" / "live.js"
NODE = shutil.which("node")
RUNNER = r"""
const fs = require("fs");
globalThis.window = globalThis;
globalThis.document = { readyState: "complete", querySelectorAll: () => [] };
require(process.argv[2]);
require(process.argv[3]);
const calls = JSON.parse(fs.readFileSync(0, "utf8"));
const out = calls.map(([fn, args]) => {
  try {
    const f = fn.startsWith("R1Live.") ? window.R1Live[fn.slice(7)] : window.R1GEN[fn];
    return { value: f(...args) };
  } catch (err) {
    return { error: String(err) };
  }
});
process.stdout.write(JSON.stringify(out));
"""


@pytest.fixture(scope="module")
def node(tmp_path_factory):
    """Evaluate a batch of calls ``[(function name, args), ...]`` in Node."""
    if NODE is None:
        pytest.fail("Expected node (./run installs Debian's npm, which brings it), got none on PATH.")
    tmp = tmp_path_factory.mktemp("jsgen")
    gen = tmp / "robotics1.js"
    gen.write_text(ref.generated(), encoding="utf-8")
    runner = tmp / "runner.js"
    runner.write_text(RUNNER, encoding="utf-8")

    def run(calls):
        done = subprocess.run([NODE, str(runner), str(gen), str(LIVE_JS)], input=json.dumps(calls),
                              capture_output=True, text=True, check=True)
        results = json.loads(done.stdout)
        errors = [(c, r["error"]) for c, r in zip(calls, results) if "error" in r]
        assert not errors, f"JavaScript errors: {errors[:3]}"
        return [r["value"] for r in results]

    return run


@functools.lru_cache(maxsize=None)
def consts():
    text = ref.generated()
    return json.loads(text.split("R1GEN.consts = ", 1)[1].split(";\n", 1)[0])


def test_generated_module_has_no_hand_typed_tolerance():
    """The tolerances the browser classifies with are the package's defaults."""
    c = consts()
    assert c["SINGULAR_TOL"] == rotations.SINGULAR_TOL
    assert c["RPPR_TOL"] == rppr.DEFAULT_TOL
    assert c["SEQUENCES"] == list(rotations.SEQUENCES)


def test_rotation_matrices_of_all_24_conventions(node):
    rng = np.random.default_rng(14)
    cases = [(seq, axes, tuple(rng.uniform(-math.pi, math.pi, 3)))
             for axes in ("moving", "fixed") for seq in rotations.SEQUENCES for _ in range(5)]
    got = node([(f"R_{seq}_{axes}", list(a)) for seq, axes, a in cases])
    for (seq, axes, a), R in zip(cases, got):
        np.testing.assert_allclose(R, rotations.rotation_from_euler(seq, a, axes=axes), atol=1e-14,
                                   err_msg=f"{seq} {axes}")


def test_axis_angle_forward(node):
    rng = np.random.default_rng(5)
    cases = []
    for _ in range(30):
        r = rng.normal(size=3)
        cases.append((list(r / np.linalg.norm(r)), float(rng.uniform(-math.pi, math.pi))))
    got = node([("R_axis_angle", [*r, t]) for r, t in cases])
    for (r, t), R in zip(cases, got):
        np.testing.assert_allclose(R, rotations.rotation_from_axis_angle(r, t), atol=1e-14)


def _euler_cases(rng):
    """Random angles, and middle angles at and near every singular value."""
    cases = []
    for axes in ("moving", "fixed"):
        for seq in rotations.SEQUENCES:
            proper = seq[0] == seq[2]
            singular = (0.0, math.pi, -math.pi) if proper else (math.pi / 2, -math.pi / 2)
            for _ in range(4):
                cases.append((seq, axes, rng.uniform(-math.pi, math.pi, 3)))
            for mid in singular:
                for offset in (0.0, 1e-12, 1e-6):
                    a = rng.uniform(-math.pi, math.pi, 3)
                    a[1] = mid + offset
                    cases.append((seq, axes, a))
    return cases


def test_euler_inverse_equals_the_package_for_all_24_conventions(node):
    rng = np.random.default_rng(2024)
    cases = _euler_cases(rng)
    mats = [rotations.rotation_from_euler(seq, a, axes=axes) for seq, axes, a in cases]
    got = node([("R1Live.eulerInverse", [R.tolist(), seq, axes]) for (seq, axes, _), R in zip(cases, mats)])
    kinds = {"regular": 0, "singular": 0}
    for (seq, axes, a), R, js in zip(cases, mats, got):
        py = rotations.euler_from_rotation(R, seq, axes=axes)
        where = f"{seq} {axes} {a}"
        assert js["kind"] == py.kind, where
        kinds[py.kind] += 1
        if py.kind == "regular":
            np.testing.assert_allclose(js["solutions"], py.solutions, atol=1e-12, err_msg=where)
            assert math.isclose(js["sigma"], py.measure, abs_tol=1e-15), where
        else:
            assert (js["fixed"], js["middle"]) == (py.combination, py.middle), where
            assert math.isclose(js["value"], py.value, abs_tol=1e-12), where
    assert kinds["singular"] >= 24 * 2 and kinds["regular"] >= 24 * 4


def test_euler_inverse_tolerance_decides_like_the_package(node):
    """Just above and below SINGULAR_TOL the class is the package's."""
    tol = rotations.SINGULAR_TOL
    cases = [(seq, mid + s * k * tol) for seq, mid in (("ZYZ", 0.0), ("XYZ", math.pi / 2))
             for s in (1, -1) for k in (0.5, 2.0)]
    mats = [rotations.rotation_from_euler(seq, (0.3, b, -0.2)) for seq, b in cases]
    got = node([("R1Live.eulerInverse", [R.tolist(), seq, "moving"]) for (seq, _), R in zip(cases, mats)])
    for (seq, b), R, js in zip(cases, mats, got):
        assert js["kind"] == rotations.euler_from_rotation(R, seq).kind, (seq, b)
    assert {js["kind"] for js in got} == {"regular", "singular"}


def test_cylinder_pose(node):
    f = rolling_cylinder.cylinder_pose
    rng = np.random.default_rng(2)
    cases = [list(rng.uniform([0.1, 0.05, 0, -math.pi, -math.pi], [1, 0.5, 3, math.pi, math.pi]))
             for _ in range(40)]
    for args, T in zip(cases, node([("cylinder_pose", c) for c in cases])):
        np.testing.assert_allclose(T, f(*args), atol=1e-13)


def test_ppr_frames_and_workspace(node):
    rng = np.random.default_rng(3)
    frames_cases, ws_cases = [], []
    for _ in range(40):
        L = float(rng.uniform(0.1, 0.8))
        frames_cases.append([*rng.uniform([0, 0, -3 * math.pi / 4], [3, 3, 0]), L])
        q1m, q2m = rng.uniform(0, 1.5, 2)
        ws_cases.append([q1m, q1m + 2 * L + rng.uniform(0.01, 1.5), q2m, q2m + 2 * L + rng.uniform(0.01, 1.5), L])
    got = node([("ppr_frames", c) for c in frames_cases])
    for (q1, q2, q3, L), frames in zip(frames_cases, got):
        want = ppr_robot.dh_chain(L).transforms((q1, q2, q3))
        np.testing.assert_allclose(frames, [np.asarray(T, float) for T in want], atol=1e-13)
    got = node([("ppr_workspace", c) for c in ws_cases])
    for (q1m, q1M, q2m, q2M, L), ws in zip(ws_cases, got):
        W = ppr_robot.workspace(L, (q1m, q1M), (q2m, q2M), Q3)
        assert math.isclose(ws["area"], float(W.area), rel_tol=1e-13)
        assert [p.kind for p in W.pieces] == consts()["PPR_PIECE_KINDS"]
        for js, p in zip(ws["pieces"], W.pieces):
            np.testing.assert_allclose([js["start"], js["end"]], np.array([p.start, p.end], float), atol=1e-13)


def test_ppr_size_condition_is_the_packages(node):
    """The browser draws the workspace exactly when the package constructs it."""
    ratio = consts()["PPR_MIN_RATIO"]
    for name, span in (("x", 1.0), ("y", 1.7071)):
        assert ratio[name] == pytest.approx(span, abs=1e-3), name
    L = 0.5
    for k in (0.999, 1.001):
        for which in ("x", "y"):
            span = (0.0, k * ratio[which] * L)
            q1_range, q2_range = ((0.0, 3.0), span) if which == "x" else (span, (0.0, 3.0))
            try:
                ppr_robot.workspace(L, q1_range, q2_range, Q3)
                built = True
            except ValueError:
                built = False
            assert built == (k > 1), (which, k)


def test_gear_train(node):
    rng = np.random.default_rng(4)
    cases = [dict(r_m=0.5, r_e=40.0, r_l=10.0, J_m_1e4=7.1, tau_m=10.0, link_resolution=0.01, pulse_rate=100.0)]
    for _ in range(40):
        cases.append(dict(zip(("r_m", "r_e", "r_l", "J_m_1e4", "tau_m"),
                              rng.uniform([0.25, 5, 2, 1, 0.5], [5, 60, 40, 20, 20])),
                          link_resolution=10 ** rng.uniform(-3, 0), pulse_rate=rng.uniform(0, 2000)))
    calls = [("gear_train", [c["r_m"], c["r_e"], c["r_l"], c["J_m_1e4"] * 1e-4, c["tau_m"], c["link_resolution"]])
             for c in cases]
    for c, js in zip(cases, node(calls)):
        want = gear_train.answers(c["r_m"], c["r_e"], c["r_l"], c["J_m_1e4"] * 1e-4, c["tau_m"],
                             c["link_resolution"], c["pulse_rate"])
        for key in ("n_me", "n_el", "n", "J_l", "ddtheta_l"):
            assert math.isclose(js[key], float(want[key]), rel_tol=1e-13), key
    assert node([("gear_train", [0.5, 40, 10, 7.1e-4, 10, 0.01])])[0]["counts"] == pytest.approx(144000, rel=1e-12)


def _rppr_targets(rng, n=60):
    """Random targets, and the exam's four classes (regular, singular-infinite, none, singular-single)."""
    L = 1.5
    targets = [([2, 2, 4, -math.pi / 4], L), ([0, 0, 3, math.pi / 2], L), ([1, 1, 2, 0], L), ([0, 1.5, 4, 0], L)]
    for _ in range(n):
        targets.append((list(rng.uniform([-3, -3, 0, -math.pi], [3, 3, 5, math.pi])), float(rng.uniform(0.5, 2.5))))
    for _ in range(10):       # on the singular cylinder, and on z0 at alpha = +-pi/2
        a, Lk = float(rng.uniform(-math.pi, math.pi)), float(rng.uniform(0.5, 2.5))
        t = float(rng.uniform(0, 2 * math.pi))
        R = abs(Lk * math.cos(a))
        targets.append(([R * math.cos(t), R * math.sin(t), 1.0, a], Lk))
        targets.append(([0.0, 0.0, 2.0, math.copysign(math.pi / 2, a)], Lk))
        for m in (-2.0, -0.5, 0.5, 2.0):   # margin = m * tol: the class turns at the package's tol
            rho = R + m * rppr.DEFAULT_TOL
            targets.append(([rho * math.cos(t), rho * math.sin(t), 1.0, a], Lk))
    return targets


def test_rppr_task_vector(node):
    rng = np.random.default_rng(55)
    cases = [[*rng.uniform([-math.pi, 0, -3, -math.pi], [math.pi, 5, 3, math.pi]), float(rng.uniform(0.5, 2.5))]
             for _ in range(40)]
    for c, r in zip(cases, node([("rppr_task", c) for c in cases])):
        np.testing.assert_allclose(np.ravel(r), rppr.task_vector(c[:4], c[4]), atol=1e-13)


def test_rppr_inverse_classification_and_branches(node):
    rng = np.random.default_rng(5)
    targets = _rppr_targets(rng)
    got = node([("R1Live.rpprInverse", [t, L]) for t, L in targets])
    seen = set()
    for (t, L), js in zip(targets, got):
        py = rppr.inverse_kinematics(t, L)
        seen.add(py.kind)
        assert js["kind"] == py.kind, (t, L)
        # q3 = sqrt(margin (rho + |c|)) is ill-conditioned at the cylinder: one ulp of
        # rho (hypot in C and in V8) in the margin moves q3 by ulp (rho + |c|) / (2 q3)
        rho, c = math.hypot(t[0], t[1]), abs(L * math.cos(t[3]))
        q3 = abs(py.solutions[0][2]) if py.kind == "regular" else 1.0
        atol = 1e-12 + 4 * np.spacing(max(rho, 1.0)) * (rho + c) / (2 * q3)
        np.testing.assert_allclose(np.reshape(js["solutions"], (-1, 4)) if js["solutions"] else np.zeros((0, 4)),
                                   np.reshape(py.solutions, (-1, 4)) if py.solutions else np.zeros((0, 4)),
                                   atol=atol, err_msg=f"{t}, L = {L}, margin {py.measure:.3g}")
        if py.kind == "singular-infinite":
            assert js["fixed"] == pytest.approx(dict(py.fixed), abs=1e-14)
    assert seen == set(rppr.KINDS)


def test_rppr_summary_text(node):
    rng = np.random.default_rng(6)
    targets = _rppr_targets(rng, n=20)
    iks = node([("R1Live.rpprInverse", [t, L]) for t, L in targets])
    texts = node([("R1Live.rpprSummary", [ik]) for ik in iks])
    for (t, L), text in zip(targets, texts):
        assert ref.same_text(text, rppr.inverse_kinematics(t, L).describe()) is None, (t, L, text)


def test_euler_describe_text(node):
    rng = np.random.default_rng(7)
    cases = _euler_cases(rng)[:120]
    mats = [rotations.rotation_from_euler(seq, a, axes=axes) for seq, axes, a in cases]
    sols = node([("R1Live.eulerInverse", [R.tolist(), seq, axes]) for (seq, axes, _), R in zip(cases, mats)])
    texts = node([("R1Live.eulerDescribe", [s]) for s in sols])
    for (seq, axes, _), R, text in zip(cases, mats, texts):
        want = rotations.euler_from_rotation(R, seq, axes=axes).describe(4)
        assert ref.same_text(text, want) is None, (text, want)


@pytest.mark.parametrize("x, p", [(0.0, 6), (1.5, 6), (-0.0555555, 6), (144000.0, 6), (1234567.0, 6),
                                  (0.000123456, 6), (1e-5, 6), (0.25, 6), (2.5e-7, 3), (-352.11267, 6)])
def test_number_format_is_pythons(node, x, p):
    got = node([("R1Live.formatGeneral", [x, p])])[0]
    assert got == f"{x:.{p}g}"


def test_same_text_catches_a_wrong_digit():
    """The comparison the browser tests use fails on a wrong digit and on a wrong word."""
    assert ref.same_text("q = (1.0000, 2.5000)", "q = (1.0000, 2.5000)") is None
    assert ref.same_text("q = (1.0001, 2.5000)", "q = (1.0000, 2.5000)") is None     # one unit: rounding
    assert ref.same_text("q = (1.0002, 2.5000)", "q = (1.0000, 2.5000)") is not None
    assert ref.same_text("regular: 1.0", "none: 1.0") is not None


def test_matrix_text_is_the_packages(node):
    from robotics1.printing import matrix_text

    rng = np.random.default_rng(8)
    mats = [rng.normal(scale=3, size=(n, n)) for n in (3, 4) for _ in range(10)]
    mats += [np.eye(4) * -1e-7, np.array([[-0.00004, 10.5, -123.45678], [0, 1, -1], [2, 3, 4]])]
    for M, text in zip(mats, node([("R1Live.matrixText", [M.tolist(), 4]) for M in mats])):
        assert ref.same_text(text, matrix_text(M)) is None, (text, matrix_text(M))


def test_axis_angle_inverse_equals_the_package(node):
    """Regular, theta = 0 and theta = pi (where the axis comes from r r^T), and near them."""
    rng = np.random.default_rng(9)
    cases = []
    for theta in list(rng.uniform(-math.pi, math.pi, 20)) + [0.0, 1e-12, math.pi, math.pi - 1e-12, 3.0, -3.1]:
        r = rng.normal(size=3)
        cases.append(rotations.rotation_from_axis_angle(r / np.linalg.norm(r), theta))
    cases += [np.eye(3), rotations.rot_z(math.pi), rotations.rot_x(-math.pi), np.diag([1.0, -1.0, -1.0])]
    got = node([("R1Live.axisAngle", [R.tolist()]) for R in cases])
    texts = node([("R1Live.axisAngleDescribe", [g]) for g in got])
    cases_seen = set()
    for R, js, text in zip(cases, got, texts):
        py = rotations.axis_angle_from_rotation(R)
        cases_seen.add(py.case)
        assert js["case"] == py.case
        assert math.isclose(js["theta"], py.theta, abs_tol=1e-12)
        if py.axis is not None:
            np.testing.assert_allclose(js["axis"], py.axis, atol=1e-9)
        assert ref.same_text(text, py.describe(4)) is None, (text, py.describe(4))
    assert cases_seen == {"regular", "theta=0", "theta=pi"}


def test_generated_module_is_kept_until_what_it_reads_changes(tmp_path, monkeypatch):
    """generate_cached: generated once, then read from the cache; generated again (and the old
    module dropped) when the digest of its inputs changes."""
    gen = ref.jsgen()
    calls = []
    monkeypatch.setattr(gen, "generate", lambda chapters: calls.append(chapters) or f"// {chapters}")
    assert gen.generate_cached((4,), cache=tmp_path) == "// (4,)"
    assert gen.generate_cached((4,), cache=tmp_path) == "// (4,)" and calls == [(4,)]
    monkeypatch.setattr(gen, "inputs_digest", lambda chapters: "changed")
    assert gen.generate_cached((4,), cache=tmp_path) == "// (4,)" and calls == [(4,), (4,)]
    assert [p.name for p in tmp_path.glob("*.js")] == ["widgets-changed.js"]
    # the Practice page's module: kept beside the widgets' one, generated by its own function
    monkeypatch.setattr(gen, "generate_practice", lambda: calls.append("practice") or "// practice")
    assert gen.generate_cached((4,), cache=tmp_path, practice=True) == "// practice"
    assert gen.generate_cached((4,), cache=tmp_path, practice=True) == "// practice" and calls[-1] == "practice"
    assert calls.count("practice") == 1
    assert sorted(p.name for p in tmp_path.glob("*.js")) == ["practice-changed.js", "widgets-changed.js"]


def test_inputs_digest_follows_the_package_and_its_data(tmp_path, monkeypatch):
    """The digest changes with the chapters asked for, and with any source or data file of the
    package (the widgets' controls now come from the exercises' specifications, not the notebooks)."""
    import shutil

    gen = ref.jsgen()
    before = gen.inputs_digest((4,))
    assert gen.inputs_digest((4,)) == before and gen.inputs_digest((5,)) != before
    package = pathlib.Path(gen.__file__).parent
    copy = tmp_path / "robotics1"
    shutil.copytree(package, copy, ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(gen, "__file__", str(copy / "jsgen.py"))
    assert gen.inputs_digest((4,)) == before
    data = copy / "exam" / "data" / "midterm-2024-11-22.toml"
    data.write_text(data.read_text() + "\n")
    assert gen.inputs_digest((4,)) != before


@pytest.mark.property
def test_live_widgets_never_show_nan_or_infinity(tmp_path):
    """For any setting of the controls in their ranges (on the sliders' steps, the ends
    included), no displayed number (result text, read-out, SVG coordinate) is
    NaN or Infinity and nothing raises (seeded; x50 cases under ./run fuzz)."""
    rng = random.Random(2311)
    gen = tmp_path / "robotics1.js"
    gen.write_text(ref.generated(), encoding="utf-8")
    settings = []
    for name in ("ex1", "ex2", "ex3", "ex4", "ex5"):
        specs = json.loads(ref.generated().split("R1GEN.specs = ", 1)[1].split(";\n", 1)[0])[name]
        for _ in range(js_fuzz.WIDGET_CASES // 5):
            settings.append((name, {key: js_fuzz.settings_of(rng, spec) for key, spec in specs.items()}))
        settings.append((name, {key: (spec["min"] if spec["kind"] != "dropdown" else 0)
                                for key, spec in specs.items()}))
        settings.append((name, {key: (spec["max"] if spec["kind"] != "dropdown" else len(spec["options"]) - 1)
                                for key, spec in specs.items()}))
    results = js_fuzz.run_node(tmp_path, js_fuzz.WIDGET_RUNNER, [gen, LIVE_JS], settings)
    failures = [(s, r) for s, r in zip(settings, results) if r.get("error") or r.get("bad")]
    assert not failures, f"{len(failures)} settings show NaN/Infinity or raise, e.g. {failures[:3]}"
