"""Property-based tests (hypothesis): never NaN, never a traceback.

For any data a function accepts, every number it returns is finite (and,
for ``robotics1.exam.solve``, passes the exercise's independent check); for
any data it refuses, the error is a ``ValueError`` whose message names the
datum given (the function's parameter, or the user's key), never an
internal name. The strategies reach the edges: zero, tiny and huge
magnitudes, exact sympy numbers, and values one ulp either side of each
classification boundary (Exercise 5's singular cylinder, sigma = 0 in
Exercise 1, a workspace rectangle exactly 2L wide).

``./run test`` runs the fixed profile ``ci`` (below, "Profiles");
``./run fuzz`` the long one, ``fuzz``. Every failure found is kept below as an
ordinary regression test (section "Regressions").
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import os
import pathlib
import re
import subprocess
import sys
import warnings

import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, assume, event, given, settings, strategies as st
from scipy.spatial.transform import Rotation

from robotics1 import exam, rotations, transforms, transmission
from robotics1 import cli as solve_tool
from robotics1.dh import dh_matrix
from robotics1.models import gear_train, ppr_robot, rolling_cylinder
from robotics1.models import rppr_robot as rppr
from robotics1.workspace import rectangle_arc_workspace

ROOT = pathlib.Path(__file__).resolve().parent.parent

# ------------------------------------------------------------------ profiles
# ``ci`` (the default, what ``./run test`` runs): derandomized, so every run tries the same
# examples, and bounded, so the property tests stay within the test-speed targets. ``fuzz``
# (``./run fuzz``, or ``HYPOTHESIS_PROFILE=fuzz``): random and long, to look for new failures; a
# failure it finds becomes an ordinary regression test (section "Regressions"). Set here, the one
# file that uses hypothesis (not in conftest.py, which every pytest process reads).

#: Examples per property in the fixed profile: enough for every strategy's
#: edge values (zero, tiny, huge, one ulp either side of a boundary) to come
#: up, few enough for the fixed profile to add a few seconds to ./run test.
CI_EXAMPLES = 25

#: Examples per property in the long profile (HYPOTHESIS_EXAMPLES=N sets another number).
FUZZ_EXAMPLES = int(os.environ.get("HYPOTHESIS_EXAMPLES", "2000"))

settings.register_profile("ci", derandomize=True, max_examples=CI_EXAMPLES, deadline=None, print_blob=True,
                          database=None, suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("fuzz", max_examples=FUZZ_EXAMPLES, deadline=None, print_blob=True, database=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

pytestmark = pytest.mark.property

BIG = sys.float_info.max
#: Magnitudes at the edges of what floats hold, and ordinary ones.
EDGES = (0.0, 5e-324, 1e-300, 1e-30, 1e-9, 1e-3, 0.5, 1.0, 1.5, 3.0, 1e3, 1e9, 1e30, 1e154, 1e200, 1e300, BIG)


# ------------------------------------------------------------------ strategies
def reals(lo=-BIG, hi=BIG):
    """Finite floats, the edges (signed) weighted up."""
    edges = [s * v for v in EDGES for s in (1, -1) if lo <= s * v <= hi] or [lo, hi]
    parts = [st.sampled_from(edges), st.floats(lo, hi, allow_nan=False, allow_infinity=False)]
    if max(lo, -10) <= min(hi, 10):
        parts.append(st.floats(max(lo, -10), min(hi, 10)))
    return st.one_of(parts)


def positives(hi=BIG):
    return reals(0, hi).filter(lambda v: v > 0)


def exacts():
    """Exact sympy numbers: rationals, multiples of pi, square roots."""
    q = st.builds(sp.Rational, st.integers(-10**6, 10**6), st.integers(1, 10**6))
    return st.one_of(q, st.builds(lambda a: a * sp.pi, q), st.builds(lambda a: sp.sqrt(abs(a)), q))


def texts(values):
    """A datum as the user types it: the exact decimal of a float, or an expression."""
    return values.map(lambda v: repr(float(v)) if isinstance(v, float) else str(v))


def datum(lo=-BIG, hi=BIG):
    return texts(st.one_of(reals(lo, hi), exacts().filter(lambda v: lo <= float(v) <= hi)))


def ulps(x):
    """``x`` and its neighbours one ulp below and above (the finite ones)."""
    return st.sampled_from([v for v in (math.nextafter(x, -math.inf), x, math.nextafter(x, math.inf))
                            if math.isfinite(v)])


# ------------------------------------------------------------------ helpers
def numbers_in(value):
    """Every number inside an answer (dicts, lists, tuples, arrays, dataclasses)."""
    if isinstance(value, bool) or isinstance(value, str) or value is None:
        return
    if isinstance(value, dict):
        for v in value.values():
            yield from numbers_in(v)
    elif isinstance(value, (list, tuple)):
        for v in value:
            yield from numbers_in(v)
    elif isinstance(value, np.ndarray):
        yield from (float(v) for v in value.ravel())
    elif isinstance(value, sp.MatrixBase):
        yield from (sympy_finite(v) for v in value)
    elif isinstance(value, sp.Basic):      # exact and sympy numbers hold any magnitude: only oo, nan fail
        yield sympy_finite(value)
    elif isinstance(value, (int, float, np.number)):
        yield float(value) if not isinstance(value, int) else 0.0
    elif hasattr(value, "__dataclass_fields__"):
        for name in value.__dataclass_fields__:
            yield from numbers_in(getattr(value, name))


def sympy_finite(v):
    return math.nan if v.has(sp.nan, sp.zoo, sp.oo, -sp.oo) else 0.0


def assert_finite(value, what="answer"):
    bad = [v for v in numbers_in(value) if not np.isfinite(v)]
    assert not bad, f"{what} holds non-finite numbers {bad[:3]}: {value!r:.300}"


#: The package's internal names that a refusal of ``exam.solve`` must never show.
INTERNAL = re.compile(r"(?<![\w\[])(r_d|x_range|y_range|q[123]_range|radius \d|x_m|x_M|y_m|y_M|phi_m|phi_M"
                      r"|angles|link_resolution)(?![\w\[])|expected (angle|ratio|value|radius|tol|[pqrRT])\b")


def refused_by_key(err, data):
    """A refusal of ``exam.solve``: a ValueError, one line, led by a key the user gave."""
    assert isinstance(err, ValueError)
    message = str(err)
    assert "\n" not in message, message
    key = message.split(":", 1)[0]
    assert key in data, f"the message names {key!r}, not one of the data {sorted(data)}: {message}"
    assert not INTERNAL.search(message), f"an internal name in {message!r}"


def solve_or_refuse(exercise, data):
    """The answers, or None when the data are refused (the refusal checked)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")        # an overflow warning is a failure too
        try:
            sol = exam.solution(exercise, data)
            answers = {**sol.answers, "result": sol.result}
        except ValueError as err:
            refused_by_key(err, data)
            event(f"{exercise}: refused")
            return None
    event(f"{exercise}: answered" + (f" ({answers['kind']})" if "kind" in answers else ""))
    assert_finite({k: v for k, v in answers.items() if not k.startswith("_")})
    return answers


def f(text):
    return float(exam.parse_value(text))


def close(a, b, scale, rel=1e-9, what=""):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    err = float(np.max(np.abs(a - b))) if a.size else 0.0
    assert err <= rel * max(1.0, scale), f"{what}: off by {err:.3g} at scale {scale:.3g}"


# ------------------------------------------------------------------ Exercise 1
AXIS_NEAR_Y = st.sampled_from([0.0, 5e-324, 1e-300, 1e-11, 1e-10, 1e-9, 1e-3]).flatmap(ulps)


@st.composite
def ex1_data(draw):
    if draw(st.booleans()):   # near sigma = 0: R_i = I, R_f about an axis one tiny tilt from y
        eps = draw(AXIS_NEAR_Y)
        return dict(alpha="0", beta="0", gamma="0", axis=f"{eps!r},1,0",
                    theta=draw(st.sampled_from(["pi/2", "pi", "-pi/3", "1e-300", "0"])))
    axis = ",".join(draw(st.lists(datum(), min_size=3, max_size=3)))
    return dict(alpha=draw(datum()), beta=draw(datum()), gamma=draw(datum()), axis=axis, theta=draw(datum()))


def rodrigues(u, theta):
    """The rotation about the unit ``u`` by ``theta``: scipy's rotation vector, or for
    a huge angle (whose rotation vector scipy cannot square) Rodrigues' formula."""
    if abs(theta) < 1e6:
        return Rotation.from_rotvec(u * theta).as_matrix()
    K = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    return np.eye(3) + math.sin(theta) * K + (1 - math.cos(theta)) * K @ K


@given(ex1_data())
def test_ex1_answers_are_finite_and_rebuild_the_rotations(data):
    a = solve_or_refuse("ex1", data)
    if a is None:
        return
    angles = [f(data[k]) for k in ("alpha", "beta", "gamma")]
    axis = np.array([f(c) for c in data["axis"].split(",")])
    axis = axis / np.max(np.abs(axis))
    R_i = Rotation.from_euler("ZXY", angles).as_matrix()
    R_f = rodrigues(axis / np.linalg.norm(axis), f(data["theta"]))
    close(a["R_i"], R_i, 1, what="R_i")
    close(a["R_f"], R_f, 1, what="R_f")
    R_if = np.array(a["R_if"])
    close(R_if, R_i.T @ R_f, 1, what="R_if")
    sigma = math.hypot(R_if[1, 0], R_if[1, 2])
    close(a["sigma"], sigma, 1, what="sigma")
    if a["kind"] == "regular":
        assert sigma > 0 and len(a["solutions"]) == 2
        for triple in a["solutions"]:
            close(Rotation.from_euler("yxy", triple).as_matrix(), R_if, 1, 1e-8, "YXY solution")
    else:
        assert sigma <= 1e-9 and a["solutions"] == [] and "fixed" in a
        (_, chi), (comb, value) = a["fixed"].items()
        for t in (-2.0, 0.0, 1.0):
            third = value - t if "+" in comb else t - value
            close(Rotation.from_euler("yxy", [t, chi, third]).as_matrix(), R_if, 1, 1e-8, "singular family")


# ------------------------------------------------------------------ Exercise 2
@given(h=datum(0), r=datum(0), d=datum(0), vartheta=datum(), varphi=datum())
def test_ex2_pose_is_finite_and_rolls_without_slipping(h, r, d, vartheta, varphi):
    data = dict(h=h, r=r, d=d, vartheta=vartheta, varphi=varphi)
    a = solve_or_refuse("ex2", data)
    if a is None:
        return
    hh, rr, dd, th, ph = (f(data[k]) for k in ("h", "r", "d", "vartheta", "varphi"))
    T = np.array(a["wTc"])
    Rz = Rotation.from_euler("z", th).as_matrix()
    origin = Rz @ [hh / 2, dd, rr]
    close(T[:3, 3], origin, max(hh, dd, rr), 1e-9, "origin")
    R_in = np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0]])
    roll = -(dd / rr)   # the rolled angle of the data as floats (what the exam computes with)
    R = Rz @ R_in @ Rotation.from_euler("z", roll).as_matrix() @ Rotation.from_euler("z", ph).as_matrix()
    close(T[:3, :3], R, 1, 1e-8, "rotation")


# ------------------------------------------------------------------ Exercise 3
@st.composite
def ex3_data(draw):
    L = draw(st.sampled_from([1.5, 1.0, 1e-300, 1e-9, 1e9, 1e300]) | positives())
    ranges = {}
    for i in (1, 2):
        lo = draw(reals())
        if draw(st.booleans()):                      # the width: exactly 2L, one ulp either side
            hi = draw(ulps(lo + 2 * L)) if math.isfinite(lo + 2 * L) else BIG
        else:
            hi = draw(reals(lo, BIG))
        ranges[f"q{i}_min"], ranges[f"q{i}_max"] = repr(lo), repr(hi)
    q3_min = draw(st.sampled_from(["-3*pi/4", "-pi", "0", "-2*pi", "-7"]) | datum(-10, 10))
    span = draw(st.sampled_from(["3*pi/4", "2*pi", "0", "pi/2"]) | texts(reals(0, 7)))
    return dict(L=repr(L), **ranges, q3_min=q3_min, q3_max=f"{q3_min} + ({span})")


def reached(points, L, lim, n_q3=121):
    """Which points a tip of the PPR robot reaches: a search over q3 (coordinates from the corner)."""
    t = np.linspace(*lim[2], n_q3)
    ok = np.zeros(len(points), dtype=bool)
    for q3 in t:
        u, v = points[:, 0] + L * np.sin(q3), points[:, 1] - L * np.cos(q3)
        ok |= (u >= 0) & (u <= lim[1][1] - lim[1][0]) & (v >= 0) & (v <= lim[0][1] - lim[0][0])
    return ok


@given(ex3_data())
def test_ex3_boundary_is_finite_and_holds_the_reachable_tips(data):
    a = solve_or_refuse("ex3", data)
    if a is None:
        return
    L = f(data["L"])
    lim = [(f(data["q1_min"]), f(data["q1_max"])), (f(data["q2_min"]), f(data["q2_max"])),
           (f(data["q3_min"]), f(data["q3_max"]))]
    w, h = lim[1][1] - lim[1][0], lim[0][1] - lim[0][0]
    assert w > 2 * L * (1 - 1e-15) and h > 2 * L * (1 - 1e-15)
    assert w * h * (1 - 1e-9) <= a["area"] <= (w + 2 * L) * (h + 2 * L) * (1 + 1e-9)
    scale = max(abs(v) for r in lim[:2] for v in r) + L
    W = a["result"]
    rng = np.random.default_rng(0)
    Q = np.column_stack([rng.uniform(*r, 200) for r in lim])
    tips = np.column_stack([Q[:, 1] - L * np.sin(Q[:, 2]), Q[:, 0] + L * np.cos(Q[:, 2])])
    assert W.contains(tips, tol=1e-9 * scale).all(), "a sampled tip lies outside the boundary"
    # the area against a grid count of the reachable points, in coordinates from the corner
    n = 80
    gx, gy = np.meshgrid((np.arange(n) + 0.5) / n * (w + 2 * L) - L, (np.arange(n) + 0.5) / n * (h + 2 * L) - L)
    estimate = reached(np.column_stack([gx.ravel(), gy.ravel()]), L, lim).mean() * (w + 2 * L) * (h + 2 * L)
    assert abs(estimate - a["area"]) <= 0.1 * a["area"], (estimate, a["area"])


# ------------------------------------------------------------------ Exercise 4
@given(r_m=datum(0), r_e=datum(0), r_l=datum(0), J_m=datum(0), tau_m=datum(),
       link_resolution_deg=datum(0), pulse_rate=datum(0))
def test_ex4_answers_are_finite_and_match_the_arcs(**data):
    a = solve_or_refuse("ex4", data)
    if a is None:
        return
    x = {k: exam.parse_value(v) for k, v in data.items()}
    n_me, n_el, n = x["r_e"] / x["r_m"], x["r_l"] / x["r_e"], x["r_l"] / x["r_m"]  # equal pitch-circle arcs
    for key, exact in (("n_me", n_me), ("n_el", n_el), ("n", n), ("J_l", x["J_m"] * n**2),
                       ("ddtheta_l", x["tau_m"] / (2 * x["J_m"] * n))):
        assert a[key] == pytest.approx(float(exact), rel=1e-12, abs=1e-300), key
    N = a["N"]
    step = lambda counts: 360 / (counts * n_el)          # noqa: E731  link degrees per count
    assert step(N) <= x["link_resolution_deg"] and (N == 1 or step(N - 1) > x["link_resolution_deg"])
    assert 4 * a["N_e"] >= N > 4 * (a["N_e"] - 1)
    assert a["dtheta_m_turns"] == pytest.approx(float(-n_me * x["pulse_rate"] / N), rel=1e-12, abs=1e-300)


# ------------------------------------------------------------------ Exercise 5
def fk_rppr(q, L):
    """The task vector written out from Table 1 (the DH product, by hand)."""
    q1, q2, q3, q4 = q
    return np.array([q3 * math.sin(q1) + L * math.cos(q1) * math.cos(q4),
                     -q3 * math.cos(q1) + L * math.sin(q1) * math.cos(q4), q2 + L * math.sin(q4), q4])


@st.composite
def ex5_data(draw):
    L = draw(st.sampled_from([1.5, 2.0, 1e-9, 1e-300, 1e300]) | positives())
    alpha = draw(st.sampled_from([0.0, math.pi / 2, -math.pi / 4, math.pi, 1e-300]) | reals(-10, 10))
    if draw(st.booleans()):   # on the singular cylinder, one ulp or one tolerance either side
        radius = abs(L * math.cos(alpha))
        phi = draw(st.sampled_from([0.0, math.pi / 2, 1.0, -2.5]))
        radius = draw(st.sampled_from([radius, radius + 1e-9, radius - 1e-9, 0.0]).flatmap(ulps))
        px, py = radius * math.cos(phi), radius * math.sin(phi)
    else:
        px, py = draw(reals()), draw(reals())
    return dict(L=repr(L), p_x=repr(px), p_y=repr(py), p_z=draw(datum()), alpha=repr(alpha))


@given(ex5_data())
def test_ex5_solutions_are_finite_and_reach_the_target(data):
    a = solve_or_refuse("ex5", data)
    if a is None:
        return
    L = f(data["L"])
    r_d = np.array([f(data[k]) for k in ("p_x", "p_y", "p_z", "alpha")])
    c = L * math.cos(r_d[3])
    rho = math.hypot(r_d[0], r_d[1])
    scale = max(rho, abs(r_d[2]), L)
    tol = rppr.DEFAULT_TOL
    if a["kind"] == "none":
        assert rho < abs(c) and a["solutions"] == []      # inside the cylinder: no q3 is real
    elif a["kind"] == "singular-infinite":
        assert rho + abs(c) <= tol * (1 + 1e-9)
        fixed = a["fixed"]
        for q1 in (-3.0, 0.0, 2.0):
            close(fk_rppr([q1, fixed["q2"], fixed["q3"], fixed["q4"]], L), r_d, scale, 2 * tol, "family")
    else:
        assert (a["kind"] == "regular") == (rho - abs(c) > tol)
        assert len(a["solutions"]) == (2 if a["kind"] == "regular" else 1)
        for q in a["solutions"]:
            close(fk_rppr(q, L), r_d, scale, 2 * tol if a["kind"] == "singular-single" else 1e-12,
                  f"FK of {q}")


# ------------------------------------------------------------------ the package's public functions
def named_refusal(err, names):
    assert isinstance(err, ValueError), repr(err)
    message = str(err)
    assert message.startswith("Expected "), message
    assert any(re.search(rf"(?<![\w]){re.escape(n)}(?![\w])", message) for n in names), \
        f"{message!r} names none of {names}"


def finite_or_named(fn, *args, names, **kwargs):
    """``fn(*args)``: its result with every number finite, or None for a refusal naming a parameter."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        try:
            out = fn(*args, **kwargs)
        except ValueError as err:
            named_refusal(err, names)
            return None
    assert_finite(out, fn.__name__)
    return out


NUM = st.one_of(reals(), exacts())


@given(st.sampled_from(["x", "y", "z"]), NUM, st.lists(NUM, min_size=3, max_size=3))
def test_rotations_are_finite_and_orthonormal(axis, angle, v):
    for fn, args, names in ((rotations.rot_x, (angle,), ["angle"]), (rotations.rot_axis, (axis, angle), ["angle"]),
                            (rotations.skew, (v,), ["v"]), (transforms.translation, v, ["x", "y", "z"]),
                            (transforms.rotation_transform, (axis, angle), ["angle"])):
        finite_or_named(fn, *args, names=names)
    R = np.asarray(rotations.rot_axis(axis, float(angle)), dtype=float)
    close(R @ R.T, np.eye(3), 1, 1e-12, "R R^T")


@given(st.lists(reals(), min_size=3, max_size=3), st.sampled_from(rotations.SEQUENCES),
       st.sampled_from(["moving", "fixed"]))
def test_euler_round_trip_is_finite(angles, sequence, axes):
    R = finite_or_named(rotations.rotation_from_euler, sequence, angles, axes=axes, names=["angles"])
    sol = finite_or_named(rotations.euler_from_rotation, R, sequence, axes=axes, names=["R"])
    for triple in sol.solutions:
        close(rotations.rotation_from_euler(sequence, triple, axes=axes), R, 1, 1e-8, "Euler round trip")


@given(st.lists(reals(), min_size=3, max_size=3), reals())
def test_axis_angle_round_trip_is_finite(axis, theta):
    r = np.array(axis)
    assume(np.any(r != 0))
    r = r / np.max(np.abs(r))
    r = r / np.linalg.norm(r)
    R = finite_or_named(rotations.rotation_from_axis_angle, r, theta, names=["r", "theta"])
    sol = finite_or_named(rotations.axis_angle_from_rotation, R, names=["R"])
    for *r2, t2 in sol.solutions:
        close(rotations.rotation_from_axis_angle(r2, t2), R, 1, 1e-8, "axis-angle round trip")


@given(st.lists(reals(), min_size=3, max_size=3), reals(), st.sampled_from(["x", "y", "z"]))
def test_transforms_are_finite(p, angle, axis):
    T = finite_or_named(transforms.transform_from, rotations.rot_axis(axis, angle), p, names=["R", "p"])
    inv = finite_or_named(transforms.invert_transform, T, names=["T"])
    if inv is not None:
        close(np.asarray(inv) @ np.asarray(T), np.eye(4), max(abs(v) for v in p), 1e-12, "T^-1 T")


@given(reals(), reals(), reals(), reals())
def test_dh_matrix_is_finite(alpha, a, d, theta):
    finite_or_named(dh_matrix, alpha, a, d, theta, names=["alpha", "a", "d", "theta"])


@given(NUM, NUM, NUM, NUM)
def test_transmission_is_finite(tau_m, J_m, J_l, n):
    names = ["tau_m", "J_m", "J_l", "n"]
    finite_or_named(transmission.link_acceleration, tau_m, J_m, J_l, n, names=names)
    finite_or_named(transmission.optimal_reduction, J_m, J_l, names=names)
    finite_or_named(transmission.matched_link_inertia, J_m, n, names=names)
    finite_or_named(transmission.speed_from_pulse_rate, tau_m, n, names=["pulse_rate", "pulses_per_turn"])
    finite_or_named(transmission.encoder_pulses_per_turn, J_m, n, names=["link_resolution_deg", "encoder_per_link"])
    train = finite_or_named(transmission.GearTrain, [J_m, J_l, n], names=["radius 0", "radius 1", "radius 2"])
    if train is not None:
        finite_or_named(train.reduction, 0, 2, names=["radius 0", "radius 2"])
        finite_or_named(train.angle, 0, 2, tau_m, names=["ratio", "value", "radius 0", "radius 2"])
        finite_or_named(gear_train.answers, J_m, J_l, n, 7.1e-4, 10.0, 0.01, 100.0, names=["radius 0", "radius 1", "radius 2", "J_m",
                                                                "link_resolution_deg",
                                                                "pulses_per_turn", "pulse_rate", "value"])


@given(NUM, NUM, NUM, NUM, NUM)
def test_rolling_cylinder_is_finite(h, r, d, vartheta, varphi):
    names = ["h", "r", "d", "vartheta", "varphi", "angle"]
    finite_or_named(rolling_cylinder.initial_pose, h, r, names=names)
    finite_or_named(rolling_cylinder.rolling, d, r, names=names)
    finite_or_named(rolling_cylinder.cylinder_pose, h, r, d, vartheta, varphi, names=names)


@given(ex3_data())
def test_workspace_is_finite(data):
    v = {k: f(x) for k, x in data.items()}
    W = finite_or_named(ppr_robot.workspace, v["L"], (v["q1_min"], v["q1_max"]), (v["q2_min"], v["q2_max"]),
                        (v["q3_min"], v["q3_max"]), names=["L", "radius", "x_range", "y_range", "x", "y",
                                                           "q1_range", "q2_range", "q3_range", "phi_M"])
    if W is not None:
        assert_finite([W.area, W.vertices], "workspace")


@given(ex5_data(), st.lists(reals(), min_size=4, max_size=4))
def test_rppr_functions_are_finite(data, q):
    L = f(data["L"])
    r_d = [f(data[k]) for k in ("p_x", "p_y", "p_z", "alpha")]
    names = ["r_d", "L", "q", "p", "alpha"]
    res = finite_or_named(rppr.inverse_kinematics, r_d, L, names=names)
    if res is not None and res.kind == "regular":
        for sign in (+1, -1):
            finite_or_named(rppr.branch, r_d, L, sign, names=names)
    finite_or_named(rppr.task_vector, q, L, names=names)
    finite_or_named(rppr.jacobian, q, L, names=names)
    finite_or_named(rppr.ws1_radius, r_d[3], L, names=names)
    finite_or_named(rppr.in_ws1, r_d[:3], r_d[3], L, names=names)
    finite_or_named(rppr.reachable_alpha, r_d[:3], L, names=names)


@given(reals(), reals(), positives(), st.sampled_from([(-3 * math.pi / 4, 0.0), (0.0, 2 * math.pi), (1.0, 1.0)]))
def test_rectangle_arc_workspace_is_finite(x0, y0, radius, phis):
    assume(math.isfinite(x0 + 3 * radius) and math.isfinite(y0 + 3 * radius))   # the ranges themselves are data
    finite_or_named(rectangle_arc_workspace, (x0, x0 + 3 * radius), (y0, y0 + 3 * radius), radius, phis,
                    names=["x_range", "y_range", "radius", "x", "y", "phi_m", "phi_M"])


# ------------------------------------------------------------------ the command line
KEYWORDS = sorted({k for keys in exam.KEYS.values() for k in keys})
TOKENS = st.one_of(
    st.sampled_from(["--json", "--exam", "--decimals", "r_d1", "r_d4", "r_d9", "7", "15", "99", "-1", "=",
                     "--help", "-h", "--", "axis=1,2", "axis=0,0,0", "nan", "x=1", "\u00b2", "a\nb=1", "\r"]),
    st.builds(lambda k, v: f"{k}={v}", st.sampled_from(KEYWORDS), datum() | st.text(max_size=12)),
    st.text(max_size=12))


def run_main(argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), warnings.catch_warnings():
        warnings.simplefilter("error")
        code = solve_tool.solve_main(argv)
    return code, out.getvalue(), err.getvalue()


@given(st.sampled_from([*exam.KEYS, "ex6", "--json", "ex\n1"]), st.lists(TOKENS, max_size=10), st.booleans())
def test_cli_exits_0_with_finite_answers_or_2_with_one_line(exercise, rest, exam_data):
    argv = [exercise, *(["--exam"] if exam_data else []), *rest]
    code, out, err = run_main(argv)
    if argv[0] in ("-h", "--help"):
        assert code == 0
        return
    assert code in (0, 2), (argv, code)
    if code == 2:
        assert out == "" and err.endswith("\n") and err.count("\n") == 1, (argv, err)
        assert err.startswith("./run solve "), err
        return
    assert err == ""
    if "--json" in rest:
        assert_finite(json.loads(out, parse_constant=lambda c: pytest.fail(f"{c} in the JSON of {argv}")))
    else:
        assert not re.search(r"\b(nan|inf)\b", out, re.IGNORECASE), (argv, out)


# ------------------------------------------------------------------ Regressions
# Each failure found by these properties (or in issue 23), as an ordinary test.

def test_regression_ex5_huge_target_is_finite():
    """Issue 23: ``p_x = 1e200`` gave q1 = nan and q3 = +-inf (q3^2 and the atan2
    arguments overflowed); with p_x = p_y = 1e308, q3 = +-inf."""
    a = exam.solve("ex5", dict(L="1.5", p_x="1e200", p_y="0", p_z="4", alpha="0"))
    assert a["kind"] == "regular"
    assert a["solutions"] == [[pytest.approx(math.pi / 2), 4.0, 1e200, 0.0],
                              [pytest.approx(-math.pi / 2), 4.0, -1e200, 0.0]]
    a = exam.solve("ex5", dict(L="1.5", p_x="1e308", p_y="1e308", p_z="4", alpha="0"))
    assert [q[2] for q in a["solutions"]] == [pytest.approx(math.sqrt(2) * 1e308),
                                             pytest.approx(-math.sqrt(2) * 1e308)]
    for q in a["solutions"]:
        close(fk_rppr(q, 1.5), [1e308, 1e308, 4, 0], 1e308, 1e-12)


def test_regression_ex5_unrepresentable_target_is_refused_by_key():
    with pytest.raises(exam.DataError, match=r"^p_x: expected \(p_x, p_y, p_z, alpha\) such that the distance "
                                             r"sqrt\(p_x\^2 \+ p_y\^2\) from z0 is finite, got \[1\.7e\+308"):
        exam.solve("ex5", dict(L="1.5", p_x="1.7e308", p_y="1.7e308", p_z="4", alpha="0"))
    with pytest.raises(exam.DataError, match=r"^p_z: expected p_z such that q2 = p_z - L sin\(alpha\) .* is finite, got -1\.7e\+308\.$"):
        exam.solve("ex5", dict(L="1e308", p_x="0", p_y="0", p_z="-1.7e308", alpha="pi/2"))


def test_regression_ex4_overflowing_reduction_is_refused_by_key():
    """Issue 23: ``r_m = 1e-300, r_l = 1e300`` gave n = inf and J_l = inf."""
    data = dict(r_m="1e-300", r_e="1", r_l="1e300", J_m="7.1e-4", tau_m="10", link_resolution_deg="0.01",
                pulse_rate="100")
    with pytest.raises(exam.DataError, match=r"^r_l: expected data whose n is a finite float, got n = 1\.00000E\+600 "
                                             r"from r_l = 1e\+300, r_m = 1e-300\.$"):
        exam.solve("ex4", data)


def test_regression_ex3_overflowing_area_is_refused_by_key():
    """Issue 23: ``q1_max = q2_max = 1e300`` gave an infinite area and an overflow warning."""
    data = dict(L="1", q1_min="-3", q1_max="1e300", q2_min="-3", q2_max="1e300", q3_min="-3*pi/4", q3_max="0")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(exam.DataError, match=r"^q2_min: expected q2_min, q2_max such that the area .* is finite"):
            exam.solve("ex3", data)


def test_regression_ex3_area_far_from_the_origin():
    """The area by Green's theorem with the origin at (0, 0) cancelled for a
    rectangle far away (terms of 1e20 for an area of 61): now from its corner."""
    near = ppr_robot.workspace(1.0, (-3.0, 3.0), (-4.0, 4.0), (-3 * math.pi / 4, 0.0)).area
    far = ppr_robot.workspace(1.0, (1e10 - 3, 1e10 + 3), (1e10 - 4, 1e10 + 4), (-3 * math.pi / 4, 0.0)).area
    assert far == pytest.approx(near, rel=1e-6)


def test_regression_ex2_names_the_users_datum():
    """Issue 23: ``r = 1e-300, d = 1e300`` was refused naming ``angle``."""
    with pytest.raises(exam.DataError, match=r"^d: expected d such that the rolled angle d/r \(r = 1e-300\) is "
                                             r"finite, got 1e\+300\.$"):
        exam.solve("ex2", dict(h="0.5", r="1e-300", d="1e300", vartheta="0", varphi="0"))


def test_regression_ex1_tiny_and_huge_axes():
    """An axis of 1e-300 (its norm underflowed to 0: NaN) or 1e300 (overflowed) is a direction."""
    for scale in ("1e-300", "1e300", "5e-324"):
        a = exam.solve("ex1", dict(alpha="0", beta="0", gamma="0", axis=f"0,{scale},0", theta="pi/2"))
        assert a["axis_unit"] == [0.0, 1.0, 0.0] and a["kind"] == "singular"


def test_regression_cli_into_a_closed_pipe_exits_quietly():
    """Issue 23: ``./run solve ex4 ... | head`` printed a BrokenPipeError traceback."""
    read, write = os.pipe()
    os.close(read)
    done = subprocess.run([sys.executable, "-m", "robotics1", "solve", "ex1", "--exam"], stdout=write,
                          stderr=subprocess.PIPE, text=True, timeout=120)
    os.close(write)
    assert done.returncode == 0 and done.stderr == ""


def test_regression_ex4_transcendental_huge_count_is_refused_not_a_sympy_error():
    """Found by the fixed profile: a count per turn of 7.2e301/pi made sympy's
    ceiling raise PrecisionExhausted (a traceback from ./run solve, after
    seconds of evaluation); counts beyond 2**53 are refused, naming the key."""
    data = dict(r_m="5e-324", r_e="1e-30", r_l="5e-324", J_m="5e-324", tau_m="0", link_resolution_deg="pi",
                pulse_rate="0")
    with pytest.raises(exam.DataError, match=r"^link_resolution_deg: expected link_resolution_deg such that the "
                                             r"counts per turn 360 / \(n_el \* link_resolution_deg\) are at most 2\*\*53"):
        exam.solve("ex4", data)
    # an exact whole count that sympy cannot tell unsimplified still rounds to itself
    assert transmission.encoder_pulses_per_turn((sp.sqrt(2) + 1) * (sp.sqrt(2) - 1) / 100, sp.Rational(1, 4)) == 144000


def test_regression_transmission_floats_that_overflow_or_underflow():
    """Found by the fixed profile: float data whose formula overflows gave inf
    (speed_from_pulse_rate) or raised OverflowError (n**2 of a float) or
    ZeroDivisionError (J_m n^2 + J_l underflowed to 0); each is now a
    ValueError naming the datum."""
    with pytest.raises(ValueError, match=r"^Expected n such that J_m n\^2 \+ J_l is not 0 in floats"):
        transmission.link_acceleration(0.0, 5e-324, 0.0, 5e-324)
    with pytest.raises(ValueError, match=r"^Expected n such that J_m n\^2 \(J_m = 1\.0\) is finite, got 1e\+200\.$"):
        transmission.matched_link_inertia(1.0, 1e200)
    with pytest.raises(ValueError, match=r"^Expected pulse_rate such that pulse_rate / pulses_per_turn"):
        transmission.speed_from_pulse_rate(1e-9, 5e-324)
    with pytest.raises(ValueError, match=r"^Expected link_resolution_deg such that the counts per turn"):
        transmission.encoder_pulses_per_turn(1e-300, 1e-300)       # k * res underflowed: ZeroDivisionError
    with pytest.raises(ValueError, match=r"^Expected radius 1 such that the reduction radius 1 / radius 0"):
        transmission.GearTrain([1e-300, 1e300]).reduction(0, 1)


def test_regression_workspace_radius_whose_square_overflows():
    """Found by the fixed profile: Arc.green squared a float radius of 1.3e154
    with ** (OverflowError); now r * r, and the area beyond floats is refused."""
    with pytest.raises(ValueError, match=r"^Expected x_range such that the area .* is finite"):
        rectangle_arc_workspace((0.0, 4e154), (0.0, 4e154), 1.3407807929942597e154, (-3 * math.pi / 4, 0.0))


def test_regression_rppr_branch_overflow_is_refused_quietly():
    """Found by the fixed profile: branch() of a target at 1e300 warned of an
    overflow (numpy) before refusing; the refusal names r_d and warns of nothing."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ValueError, match=r"^Expected r_d such that p_x\^2 \+ p_y\^2 - L\^2 cos\^2\(alpha\) is finite"):
            rppr.branch([0.0, 1e300, 0.0, 0.0], 1e200)


def test_regression_cli_error_is_one_line_naming_the_argument():
    """Found while fuzzing the command line: a key or an exercise name holding a
    line break printed a two-line error, and --decimals with a Unicode digit
    ("\u00b2".isdigit() is True) printed int()'s own message."""
    assert run_main(["ex1", "a\nb=1"]) == (2, "", "./run solve ex1: 'a\\nb': unknown key for ex1 "
                                                  "(its keys: alpha beta gamma axis theta).\n")
    assert run_main(["ex\n1"])[2] == ("./run solve ex\\n1: exercise: expected one of ex1, ex2, ex3, ex4, ex5, "
                                      "got 'ex\\n1'.\n")
    assert run_main(["ex1", "--exam", "--decimals", "\u00b2"])[2] == \
        "./run solve ex1: --decimals: expected a whole number 0..15.\n"


def test_regression_invert_transform_and_workspace_overflow_quietly():
    """Found by the long profile: invert_transform of a position at 1.8e308 and a
    workspace of radius 1.8e308 returned inf / warned of an overflow (numpy)
    before refusing; now a ValueError naming the datum, and no warning."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        T = transforms.transform_from(rotations.rot_x(1e-9), [0.0, BIG, BIG])
        with pytest.raises(ValueError, match=r"^Expected T such that the inverse's position"):
            transforms.invert_transform(T)
        with pytest.raises(ValueError, match=r"^Expected (x_range|y_range) such that"):
            ppr_robot.workspace(BIG, (0.0, BIG), (0.0, 5e-324), (0, 0), check_size=False)


@pytest.mark.xfail(strict=True, reason="left open: at 2**53 a float cannot hold L-sized details, so the corners "
                                       "(absolute coordinates) round to 2 and the area is 7 % too large")
def test_open_ex3_area_where_floats_are_coarser_than_the_link():
    """Found by the long profile, not fixed: a rectangle at q2 = 2**53 (ulp 2) with L = 1.5."""
    a = exam.solve("ex3", dict(L="1.5", q1_min="0", q1_max="1000", q2_min="9007199254740992",
                               q2_max="9007199254740996", q3_min="-3*pi/4", q3_max="-3*pi/4 + 2*pi"))
    assert a["area"] <= (4 + 3) * (1000 + 3)
