"""Seeded practice variants of the exam: ``./run variant --seed N``.

Draws new data for the five exercises from ``numpy.random.default_rng(N)``,
in ranges that keep each exercise meaningful (angles on a pi/12 grid, lengths
on a 5 cm grid, workspace rectangles wider than 2L, ...) and, about one time
in three per exercise, an edge case: a singular YXY case (chi = 0 or pi) or
theta = pi in Exercise 1, the quarter turn d = pi r / 2 in Exercise 2, the
exam's own q3 range in Exercise 3, and in Exercise 5 targets on the singular
cylinder (one solution, or q1 free on z_0) and outside the workspace.

Every answer comes from ``robotics1.exam.solve`` (the functions that
``./run solve`` and the chapters use) and is then verified by an
independent route, here, without the package: scipy's Rotation for the
orientations and the cylinder's pose, sampled joint values and a brute-force
grid for the workspace, pitch-circle arc lengths and a scan over the
reduction for the gears, the DH product written out and a least-squares
search for the RPPR robot. A failed check stops the tool (exit code 1).

Writes ``_build/variants/seed-N/``: ``statement.md`` and ``solution.md``
(Markdown with $math$), ``page.md`` (the same as a page in the book's style:
exercise statements, solutions in dropdowns, answer boxes checked in the
page) and ``figures/``. ``--practice DIR`` writes the book's Practice part
instead: one page per seed of ``PRACTICE_SEEDS`` and an index (``./run
build`` calls it for ``book/practice``).
"""

from __future__ import annotations

import argparse
import math
import pathlib
import shutil
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import sympy as sp  # noqa: E402
from scipy.optimize import least_squares  # noqa: E402
from scipy.spatial.transform import Rotation  # noqa: E402

from robotics1 import exam  # noqa: E402

#: The seeds of the book's Practice part (each page: ``./run variant --seed N``).
PRACTICE_SEEDS = (1, 2, 3)
EDGE_RATE = 1 / 3        # how often an exercise gets an edge case
FIG_DPI = 80             # the figures stay light (a page with five of them is ~0.3 MB)


# ------------------------------------------------------------------ drawing the data
def _angle(rng, lo=-11, hi=12, step=12, nonzero=False):
    """k pi / step as an exact string, k in [lo, hi)."""
    while True:
        k = int(rng.integers(lo, hi))
        if k or not nonzero:
            return str(sp.pi * k / step)


def _grid(rng, lo, hi, step):
    """A number on a decimal grid, as an exact decimal string."""
    n = int(rng.integers(0, round((hi - lo) / step) + 1))
    value = sp.Rational(str(lo)) + n * sp.Rational(str(step))
    return _decimal(value)


def _decimal(value) -> str:
    value = sp.Rational(value)
    text = f"{float(value):.10g}"
    assert sp.Rational(text) == value
    return text


def draw(seed: int) -> dict:
    """The data of every exercise for ``seed`` (values as exact strings) and the edge cases drawn."""
    rng = np.random.default_rng(seed)
    edge = {ex: bool(rng.random() < EDGE_RATE) for ex in ("ex1", "ex2", "ex3")}
    data, notes = {}, {}

    # ex1: ZXY Euler angles, an axis of small integers, an angle
    if edge["ex1"]:
        which = ["chi = 0", "chi = pi", "theta = pi"][int(rng.integers(3))]
        gamma, theta = _angle(rng, nonzero=True), _angle(rng, 1, 12, nonzero=True)
        sign = int(rng.choice([-1, 1]))
        if which == "chi = 0":      # R_i = Ry(gamma), R_f about +-y_w: R_if = Ry(.)
            d1 = dict(alpha="0", beta="0", gamma=gamma, axis=f"0, {sign}, 0", theta=theta)
        elif which == "chi = pi":   # R_i = Rx(pi) Ry(gamma), R_f = Ry(.): R_if = Ry(.) Rx(pi) Ry(.)
            d1 = dict(alpha="0", beta="pi", gamma=gamma, axis=f"0, {sign}, 0", theta=theta)
        else:
            d1 = dict(alpha=_angle(rng), beta=_angle(rng), gamma=_angle(rng), axis=_axis(rng), theta="pi")
        notes["ex1"] = f"edge case: {which}"
    else:
        d1 = dict(alpha=_angle(rng), beta=_angle(rng), gamma=_angle(rng), axis=_axis(rng),
                  theta=_angle(rng, 1, 12, nonzero=True))
    data["ex1"] = d1

    # ex2: a cylinder [m], rolled by d, turned twice
    h, r = _grid(rng, 0.2, 1.0, 0.05), _grid(rng, 0.05, 0.3, 0.05)
    d = str(sp.pi * sp.Rational(r) / 2) if edge["ex2"] else _grid(rng, 0.2, 3.0, 0.1)
    if edge["ex2"]:
        notes["ex2"] = "edge case: d = pi r / 2, a quarter turn (x_c ends along -z_w before the turns)"
    data["ex2"] = dict(h=h, r=r, d=d, vartheta=_angle(rng, -5, 7, 6, nonzero=True),
                       varphi=_angle(rng, -5, 7, 6, nonzero=True))

    # ex3: the PPR robot's joint limits, each range longer than 2L
    L = _grid(rng, 0.3, 1.0, 0.1)
    Lr = sp.Rational(L)
    q1m, q2m = _grid(rng, 0, 1.5, 0.5), _grid(rng, 0, 1.5, 0.5)
    q1M = _decimal(sp.Rational(q1m) + 2 * Lr + sp.Rational(_grid(rng, 0.2, 2.0, 0.1)))
    q2M = _decimal(sp.Rational(q2m) + 2 * Lr + sp.Rational(_grid(rng, 0.2, 2.0, 0.1)))
    if edge["ex3"]:
        q3 = ("-3*pi/4", "0")
        notes["ex3"] = "the exam's range of q3"
    else:
        lo = int(rng.integers(-6, 3))                 # q3_min = lo pi/4
        span = int(rng.integers(1, 6))                # q3_max - q3_min = span pi/4
        q3 = (str(sp.pi * lo / 4), str(sp.pi * (lo + span) / 4))
    data["ex3"] = dict(L=L, q1_min=q1m, q1_max=q1M, q2_min=q2m, q2_max=q2M, q3_min=q3[0], q3_max=q3[1])

    # ex4: gears [cm], inertia, torque, resolution, count rate
    data["ex4"] = dict(r_m=_grid(rng, 0.5, 2.0, 0.5), r_e=_grid(rng, 10, 60, 5), r_l=_grid(rng, 5, 40, 5),
                       J_m=_decimal(sp.Rational(_grid(rng, 1, 20, 0.5)) / 10000), tau_m=_grid(rng, 0.5, 10, 0.5),
                       link_resolution_deg=str(rng.choice(["0.005", "0.01", "0.02", "0.05", "0.1"])),
                       pulse_rate=_grid(rng, 50, 1000, 50))

    # ex5: L and three targets: a regular one and two of the other kinds
    L5 = _grid(rng, 0.5, 2.0, 0.25)
    kinds = ["regular"] + list(rng.choice(["singular-single", "singular-infinite", "none", "regular"], size=2,
                                          replace=False))
    targets = [_target(rng, kind, sp.Rational(L5)) for kind in kinds]
    data["ex5"] = dict(L=L5, targets=targets)
    notes["ex5"] = "targets drawn as: " + ", ".join(kinds)
    return {"seed": seed, "data": data, "notes": notes}


def _axis(rng) -> str:
    while True:
        v = rng.integers(-2, 3, size=3)
        if v.any():
            return ", ".join(str(int(c)) for c in v)


def _target(rng, kind, L) -> dict:
    alpha = sp.pi * int(rng.integers(-5, 7)) / 6
    c = sp.Abs(L * sp.cos(alpha))
    pz = _grid(rng, 0, 5, 0.5)
    if kind == "singular-infinite":
        return dict(p_x="0", p_y="0", p_z=pz, alpha=str(sp.pi / 2 * int(rng.choice([-1, 1]))))
    if kind == "singular-single":
        while c == 0:
            alpha = sp.pi * int(rng.integers(-2, 3)) / 6
            c = sp.Abs(L * sp.cos(alpha))
        t = sp.pi * int(rng.integers(-3, 5)) / 4
        return dict(p_x=str(sp.nsimplify(c * sp.cos(t))), p_y=str(sp.nsimplify(c * sp.sin(t))), p_z=pz,
                    alpha=str(alpha))
    if kind == "none":          # strictly inside the cylinder of radius c >= L/2
        alpha = sp.pi * int(rng.integers(-2, 3)) / 6
        c = sp.Abs(L * sp.cos(alpha))
        rho = c * sp.Rational(int(rng.integers(0, 5)), 5)
        t = sp.pi * int(rng.integers(-3, 5)) / 4
        return dict(p_x=str(sp.nsimplify(rho * sp.cos(t))), p_y=str(sp.nsimplify(rho * sp.sin(t))), p_z=pz,
                    alpha=str(alpha))
    while True:                 # regular: clear of the cylinder by more than 1/2 m in rho^2
        px, py = _grid(rng, -3, 3, 0.5), _grid(rng, -3, 3, 0.5)
        if sp.Rational(px) ** 2 + sp.Rational(py) ** 2 - c ** 2 > sp.Rational(1, 2):
            return dict(p_x=px, p_y=py, p_z=pz, alpha=str(alpha))


def _ex5_data(L, target):
    return dict(L=L, **target)


# ------------------------------------------------------------------ solving and checking
def solve_all(variant: dict) -> dict:
    """The answers of every exercise, from robotics1.exam.solve."""
    d = variant["data"]
    out = {ex: exam.solve(ex, d[ex], objects=True) for ex in ("ex1", "ex2", "ex3", "ex4")}
    out["ex5"] = [exam.solve("ex5", _ex5_data(d["ex5"]["L"], t)) for t in d["ex5"]["targets"]]
    return out


def _f(text) -> float:
    return float(exam.parse_value(text))


def check_all(variant: dict, answers: dict) -> dict:
    """Verify every answer by an independent route; a list of what was checked per exercise."""
    d = variant["data"]
    return {"ex1": check_ex1(d["ex1"], answers["ex1"]), "ex2": check_ex2(d["ex2"], answers["ex2"]),
            "ex3": check_ex3(d["ex3"], answers["ex3"]), "ex4": check_ex4(d["ex4"], answers["ex4"]),
            "ex5": check_ex5(d["ex5"], answers["ex5"])}


def _close(a, b, tol, what):
    err = float(np.max(np.abs(np.asarray(a, dtype=float) - np.asarray(b, dtype=float))))
    if not err <= tol:
        raise AssertionError(f"{what}: off by {err:.3g} (allowed {tol:g})")
    return err


def check_ex1(d, a) -> list:
    ang = [_f(d[k]) for k in ("alpha", "beta", "gamma")]
    axis = np.array([_f(c) for c in d["axis"].split(",")])
    R_i = Rotation.from_euler("ZXY", ang).as_matrix()              # scipy: upper case = intrinsic (moving)
    R_f = Rotation.from_rotvec(axis / np.linalg.norm(axis) * _f(d["theta"])).as_matrix()
    R_if = R_i.T @ R_f
    done = [f"R_i, R_f, R_if equal scipy's Rotation (ZXY intrinsic, rotation vector) to "
            f"{max(_close(a['R_i'], R_i, 1e-12, 'R_i'), _close(a['R_f'], R_f, 1e-12, 'R_f'), _close(a['R_if'], R_if, 1e-12, 'R_if')):.0e}"]
    sigma = math.hypot(R_if[1, 0], R_if[1, 2])
    if a["kind"] == "regular":
        assert sigma > 1e-9 and len(a["solutions"]) == 2
        errs = []
        for triple in a["solutions"]:
            errs.append(_close(Rotation.from_euler("yxy", triple).as_matrix(), R_if, 1e-10, "YXY solution"))
            errs.append(_close(R_i @ Rotation.from_euler("yxy", triple).as_matrix() @ R_f.T, np.eye(3), 1e-10,
                               "R_i R_if(solution) R_f^T"))
        done.append(f"both YXY triples rebuild R_if with scipy (extrinsic yxy) and R_i R_if R_f^T = I, "
                    f"to {max(errs):.0e}")
    else:
        assert sigma < 1e-9, f"singular answer but sigma = {sigma}"
        (_, chi), (comb, value) = a["fixed"].items()
        errs = []
        for t in np.linspace(-3, 3, 7):
            third = value - t if "+" in comb else t - value
            errs.append(_close(Rotation.from_euler("yxy", [t, chi, third]).as_matrix(), R_if, 1e-10,
                               "singular family"))
        done.append(f"sigma from the matrix is {sigma:.1e}: singular; 7 members of the family "
                    f"({comb} = {value:.4f}) rebuild R_if to {max(errs):.0e}")
    return done


def check_ex2(d, a) -> list:
    h, r, dd, th, ph = (_f(d[k]) for k in ("h", "r", "d", "vartheta", "varphi"))
    T = np.array(a["wTc"])
    Rz = Rotation.from_euler("z", th).as_matrix()
    R_in = np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0]])
    e1 = _close(T[:3, 3], Rz @ [h / 2, dd, r], 1e-12, "origin")
    e2 = _close(T[:3, :3], Rz @ R_in @ Rotation.from_euler("z", ph - dd / r).as_matrix(), 1e-12, "rotation")
    # rolling without slipping: the body turned by -d/r about z_c while its axis moved by d
    return [f"origin = Rz(vartheta) (h/2, d, r) and R = Rz(vartheta) R_in Rz(varphi - d/r) by scipy, "
            f"to {max(e1, e2):.0e}"]


def _reachable(points, d, n_q3=361):
    L = _f(d["L"])
    (q1m, q1M), (q2m, q2M) = (_f(d["q1_min"]), _f(d["q1_max"])), (_f(d["q2_min"]), _f(d["q2_max"]))
    t = np.linspace(_f(d["q3_min"]), _f(d["q3_max"]), n_q3)
    ok = np.zeros(len(points), dtype=bool)
    for q3 in t:
        u, v = points[:, 0] + L * np.sin(q3), points[:, 1] - L * np.cos(q3)
        ok |= (u >= q2m) & (u <= q2M) & (v >= q1m) & (v <= q1M)
    return ok


def check_ex3(d, a) -> list:
    L = _f(d["L"])
    lim = [(_f(d["q1_min"]), _f(d["q1_max"])), (_f(d["q2_min"]), _f(d["q2_max"])),
           (_f(d["q3_min"]), _f(d["q3_max"]))]
    rng = np.random.default_rng(0)
    Q = np.column_stack([rng.uniform(*r, 5000) for r in lim])
    tips = np.column_stack([Q[:, 1] - L * np.sin(Q[:, 2]), Q[:, 0] + L * np.cos(Q[:, 2])])
    W = a["_boundary"]
    assert W.contains(tips).all(), "a sampled tip lies outside the boundary"
    V = np.array(a["vertices"])
    t = np.linspace(*lim[2], 40001)
    for x, y in V:
        u, v = x + L * np.sin(t), y - L * np.cos(t)
        tol = 1e-7       # the q3 grid step is < 1e-4 rad: cos/sin within 1e-8 of any angle
        assert ((u >= lim[1][0] - tol) & (u <= lim[1][1] + tol) & (v >= lim[0][0] - tol)
                & (v <= lim[0][1] + tol)).any(), f"vertex ({x}, {y}) is not reached"
    h = max(np.ptp(V[:, 0]), np.ptp(V[:, 1])) / 250     # 250 cells across: ~6e4 cells
    x0, x1 = V[:, 0].min() - 2 * h, V[:, 0].max() + 2 * h
    y0, y1 = V[:, 1].min() - 2 * h, V[:, 1].max() + 2 * h
    gx, gy = np.meshgrid(np.arange(x0 + h / 2, x1, h), np.arange(y0 + h / 2, y1, h))
    estimate = _reachable(np.column_stack([gx.ravel(), gy.ravel()]), d).sum() * h * h
    rel = abs(estimate - a["area"]) / a["area"]
    assert rel < 0.01, f"grid area {estimate} vs {a['area']}"
    return ["5000 sampled joint values: every tip inside the boundary",
            f"every vertex P1..P{len(V)} is reached by joint values in range (search over q3)",
            f"area by a grid of {gx.size} cells {h:.3g} m wide: {estimate:.4f}, relative difference {rel:.1e} (< 1 %)"]


def check_ex4(d, a) -> list:
    r_m, r_e, r_l, J_m, tau, res, rate = (_f(d[k]) for k in exam.KEYS["ex4"])
    th_m = 1.0
    th_e = -r_m * th_m / r_e          # equal arc lengths, opposite senses
    th_l = -r_e * th_e / r_l
    n = th_m / th_l
    _close([a["n_me"], a["n_el"], a["n"]], [-th_m / th_e, -th_e / th_l, n], 1e-12 * max(1, n), "reductions")
    grid = np.linspace(0.5 * n, 1.5 * n, 20001)
    acc = tau / (J_m * grid + a["J_l"] / grid)
    assert abs(grid[np.argmax(acc)] - n) <= 1e-3 * n, "the matched inertia does not maximise the acceleration"
    _close(a["ddtheta_l"], acc.max(), 1e-9 * acc.max(), "acceleration")
    step = lambda N: 360 / N * abs(th_l / th_e)   # noqa: E731  link degrees per count
    assert step(a["N"]) <= res * (1 + 1e-12) and step(a["N"] - 1) > res, "N is not the least count"
    assert 4 * a["N_e"] >= a["N"] > 4 * (a["N_e"] - 1), "disc lines"
    _close(a["dtheta_m_turns"], rate / a["N"] * th_m / th_e, 1e-12, "motor speed")
    return ["reductions from equal pitch-circle arcs of meshing gears (senses alternate)",
            f"J_l maximises the link acceleration over the reduction (scan, 1e-3), acceleration equal to 1e-9",
            f"N = {a['N']} counts resolve {res} deg on the link, {a['N'] - 1} do not; N_e = ceil(N/4)",
            "motor speed from counts per second through the arc ratios"]


def fk_rppr(q, L):
    """The task vector from Table 1: the product of the four DH matrices, written out."""
    def A(alpha, a_, d_, theta):
        ca, sa, ct, st = math.cos(alpha), math.sin(alpha), math.cos(theta), math.sin(theta)
        return np.array([[ct, -st * ca, st * sa, a_ * ct], [st, ct * ca, -ct * sa, a_ * st],
                         [0, sa, ca, d_], [0, 0, 0, 1]])
    q1, q2, q3, q4 = q
    T = A(0, 0, 0, q1) @ A(math.pi / 2, 0, q2, 0) @ A(0, 0, q3, 0) @ A(0, L, 0, q4)
    return np.array([*T[:3, 3], q4])


def check_ex5(d, answers) -> list:
    L = _f(d["L"])
    done = []
    for k, (t, a) in enumerate(zip(d["targets"], answers), start=1):
        r_d = np.array([_f(t[c]) for c in ("p_x", "p_y", "p_z", "alpha")])
        if a["kind"] in ("regular", "singular-single"):
            err = max(_close(fk_rppr(q, L), r_d, 1e-9, f"FK of target {k}") for q in a["solutions"])
            done.append(f"target {k} ({a['kind']}): the DH product of each solution gives r_d to {err:.0e}")
        elif a["kind"] == "singular-infinite":
            f = a["fixed"]
            err = max(_close(fk_rppr([q1, f["q2"], f["q3"], f["q4"]], L), r_d, 1e-9, f"family of target {k}")
                      for q1 in np.linspace(-math.pi, math.pi, 9))
            done.append(f"target {k} (q1 free): 9 values of q1 all give r_d, to {err:.0e}")
        else:
            best = min(np.linalg.norm(least_squares(lambda q: fk_rppr(q, L) - r_d, x0=x0).fun)
                       for x0 in ([0, 0, 1, 0], [2, 1, -1, 1], [-2, 0, 0.5, -1]))
            assert best > 1e-3, f"target {k}: least squares reached it ({best})"
            done.append(f"target {k} (none): least squares from 3 starts stays {best:.3f} away")
    return done


# ------------------------------------------------------------------ figures
def _save(fig, path):
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=FIG_DPI, metadata={"Software": None})
    plt.close(fig)


def figures(variant: dict, answers: dict, folder: pathlib.Path) -> dict:
    """Draw the variant's figures into ``folder``; their file names by role."""
    from robotics1.plotting.frames import make_3d_axes, plot_cylinder, plot_frame, plot_ground
    from robotics1.plotting.gears import plot_gear_train
    from robotics1.plotting.robots import plot_boundary
    from robotics1.models.gear_train import gear_train

    d = variant["data"]
    names = {}
    # Exercise 1 (solution): RF_i and RF_f
    fig = plt.figure(figsize=(4.4, 3.6))
    ax = make_3d_axes(fig.add_subplot(projection="3d"), limits=1.1, elev=22, azim=-55)
    plot_frame(np.eye(3), ax=ax, label="w", colors=("0.6", "0.6", "0.6"), linewidth=1.0)
    plot_frame(np.array(answers["ex1"]["R_i"]), ax=ax, label="i", linewidth=1.5)
    plot_frame(np.array(answers["ex1"]["R_f"]), ax=ax, label="f", linewidth=2.5)
    fig.tight_layout()
    _save(fig, folder / "ex1-frames.png")
    names["ex1"] = "ex1-frames.png"
    # Exercise 2: the cylinder at rest (statement) and at the end (solution)
    h, r = _f(d["ex2"]["h"]), _f(d["ex2"]["r"])
    T_end = np.array(answers["ex2"]["wTc"])
    for role, T in (("rest", None), ("end", T_end)):
        T_rest = np.array([[0, 0, 1, h / 2], [1, 0, 0, 0], [0, 1, 0, r], [0, 0, 0, 1]], dtype=float)
        pose = T_rest if T is None else T
        span = max(h, 2 * r, 0.3) * 0.8 + (0 if T is None else np.abs(T[:2, 3]).max())
        fig = plt.figure(figsize=(4.6, 3.6))
        ax = make_3d_axes(fig.add_subplot(projection="3d"),
                          limits=[(-span, span), (-span, span), (0, max(2.5 * r, 0.3))], elev=24, azim=-58)
        top = max(2.5 * r, 0.3)
        ax.set_zticks([0, round(top / 2, 2), round(top, 2)])
        plot_ground(ax)
        plot_frame(np.eye(4), ax=ax, length=0.6 * max(h, 0.3), label="w", colors=("0.5", "0.5", "0.5"),
                   linewidth=1.0)
        plot_cylinder(pose, r, h, ax=ax)
        plot_frame(pose, ax=ax, length=0.6 * max(h, 2 * r), label="c")
        fig.tight_layout()
        _save(fig, folder / f"ex2-{role}.png")
        names[f"ex2-{role}"] = f"ex2-{role}.png"
    # Exercise 3 (solution): the workspace with its vertices
    fig, ax = plt.subplots(figsize=(5.2, 4.2))
    plot_boundary(answers["ex3"]["_boundary"], ax=ax, color="gold", fontsize=10)
    q1m, q1M, q2m, q2M = (_f(d["ex3"][k]) for k in ("q1_min", "q1_max", "q2_min", "q2_max"))
    ax.add_patch(plt.Rectangle((q2m, q1m), q2M - q2m, q1M - q1m, fill=False, ls="--", color="0.4"))
    ax.set(xlabel="$x_w$ [m]", ylabel="$y_w$ [m]")
    fig.tight_layout()
    _save(fig, folder / "ex3-workspace.png")
    names["ex3"] = "ex3-workspace.png"
    # Exercise 4 (statement): the gear train with its radii
    fig, ax = plt.subplots(figsize=(5.6, 3.0))
    train = gear_train(*(_f(d["ex4"][k]) for k in ("r_m", "r_e", "r_l")))
    plot_gear_train(train, ax=ax)
    fig.tight_layout()
    _save(fig, folder / "ex4-gears.png")
    names["ex4"] = "ex4-gears.png"
    # Exercise 5 (solution): the targets seen from above, with the singular cylinders
    fig, ax = plt.subplots(figsize=(4.6, 4.0))
    L5 = _f(d["ex5"]["L"])
    lim = 0.5
    for k, t in enumerate(d["ex5"]["targets"], start=1):
        px, py, al = _f(t["p_x"]), _f(t["p_y"]), _f(t["alpha"])
        rad = abs(L5 * math.cos(al))
        color = f"C{k - 1}"
        ax.add_patch(plt.Circle((0, 0), rad, fill=False, color=color, ls="--", lw=1.2))
        ax.plot(px, py, "o", color=color, ms=7, mfc="none" if answers["ex5"][k - 1]["kind"] == "none" else color)
        ax.annotate(f"$r_{{d{k}}}$", (px, py), xytext=(5, 5), textcoords="offset points", color=color)
        lim = max(lim, abs(px), abs(py), rad)
    ax.plot(0, 0, "k+")
    ax.set(xlim=(-1.2 * lim, 1.2 * lim), ylim=(-1.2 * lim, 1.2 * lim), aspect="equal", xlabel="$x_0$ [m]",
           ylabel="$y_0$ [m]")
    fig.tight_layout()
    _save(fig, folder / "ex5-targets.png")
    names["ex5"] = "ex5-targets.png"
    return names


# ------------------------------------------------------------------ text
def _tex(value) -> str:
    """A datum in LaTeX: plain decimals as typed, expressions typeset."""
    text = str(value).strip()
    try:
        float(text)
        return text
    except ValueError:
        return sp.latex(exam.parse_value(text))


def _num(x, dec=4) -> str:
    return f"{round(float(x), dec) + 0.0:.{dec}f}"   # no "-0.0000"


def _pmatrix(M, dec=4) -> str:
    return r"\begin{pmatrix} " + r" \\ ".join(" & ".join(_num(v, dec) for v in row) for row in M) + r" \end{pmatrix}"


def _decimals_for(x, significant=4) -> int:
    """Decimals that give about ``significant`` digits (at least 0, at most 6)."""
    if x == 0:
        return 4
    return int(min(6, max(0, significant - 1 - math.floor(math.log10(abs(x))))))


def _ex1_boxes(sigma, chi, phi, psi_or_combination):
    """The same four boxes for a regular and a singular case (they give nothing away)."""
    return [("sigma", "σ", sigma, 4), ("chi", "χ, the one with sin χ ≥ 0 [rad]", chi, 4),
            ("phi", "φ of that solution [rad] (or free)", phi, 4),
            ("psi", "ψ of that solution [rad] (if φ is free: the fixed φ + ψ or φ − ψ)", psi_or_combination, 4)]


class Exercise:
    """The parts of one exercise of a variant: statement, figures, solution, checks, answer boxes."""

    def __init__(self, number, title):
        self.number, self.title = number, title
        self.statement, self.solution, self.checks = "", "", []
        self.figures = []      # (role: "statement" | "solution", file, caption)
        self.boxes = []        # (key, label, value, decimals)   value: float or str (choice)
        self.choices = {}      # key -> options, for a str answer


def build(variant: dict, answers: dict, checks: dict, figs: dict) -> list:
    """The five exercises of the variant as text."""
    d = variant["data"]
    out = []
    # ---- 1
    e = Exercise(1, "Orientation")
    d1, a1 = d["ex1"], answers["ex1"]
    axis = [exam.parse_value(c) for c in d1["axis"].split(",")]
    e.statement = (
        "The end-effector of a robot has an initial orientation given by the ZXY Euler angles "
        f"$(\\alpha, \\beta, \\gamma) = ({_tex(d1['alpha'])}, {_tex(d1['beta'])}, {_tex(d1['gamma'])})$ [rad] "
        "and must reach the final orientation given by the axis-angle pair $(\\boldsymbol{r}, \\theta)$, with "
        f"$\\boldsymbol{{r}}$ along $({', '.join(sp.latex(c) for c in axis)})$ (normalise it) and "
        f"$\\theta = {_tex(d1['theta'])}$ rad. Find the rotation matrix $\\boldsymbol{{R}}_{{if}}$ between the two "
        "orientations and represent it by the RPY-type angles $(\\phi, \\chi, \\psi)$ about the fixed axes YXY "
        "(all the solutions, or what is left when they are infinitely many).")
    sol = [f"$\\boldsymbol{{R}}_i = \\boldsymbol{{R}}_z(\\alpha)\\boldsymbol{{R}}_x(\\beta)\\boldsymbol{{R}}_y(\\gamma) = "
           f"{_pmatrix(a1['R_i'])}$, and with the unit axis "
           f"$\\boldsymbol{{r}} = ({', '.join(_num(c) for c in a1['axis_unit'])})$, Rodrigues' formula gives "
           f"$\\boldsymbol{{R}}_f = {_pmatrix(a1['R_f'])}$.",
           f"$\\boldsymbol{{R}}_{{if}} = \\boldsymbol{{R}}_i^T \\boldsymbol{{R}}_f = {_pmatrix(a1['R_if'])}$, "
           f"$\\sigma = \\sqrt{{R_{{21}}^2 + R_{{23}}^2}} = |\\sin\\chi| = {_num(a1['sigma'])}$."]
    if a1["kind"] == "regular":
        (p1, c1, s1), (p2, c2, s2) = a1["solutions"]
        sol.append("Regular ($\\sigma \\neq 0$): two solutions, "
                   f"$(\\phi^+, \\chi^+, \\psi^+) = ({_num(p1)}, {_num(c1)}, {_num(s1)})$ and "
                   f"$(\\phi^-, \\chi^-, \\psi^-) = ({_num(p2)}, {_num(c2)}, {_num(s2)})$ rad, with "
                   "$\\chi^\\pm = \\mathrm{ATAN2}\\{\\pm\\sigma, R_{22}\\}$, "
                   "$\\phi^\\pm = \\mathrm{ATAN2}\\{\\pm R_{21}, \\mp R_{23}\\}$, "
                   "$\\psi^\\pm = \\mathrm{ATAN2}\\{\\pm R_{12}, \\pm R_{32}\\}$.")
        e.boxes = _ex1_boxes(a1["sigma"], c1, p1, s1)
    else:
        (_, chi), (comb, value) = a1["fixed"].items()
        tex_comb = "\\phi + \\psi" if "+" in comb else "\\phi - \\psi"
        family = (f"{_num(value)} - \\phi" if "+" in comb
                  else f"\\phi {'-' if value >= 0 else '+'} {_num(abs(value))}")
        sol.append(f"Singular ($\\sigma = 0$, $\\chi = {_num(chi)}$): infinitely many solutions; only "
                   f"${tex_comb} = {_num(value)}$ rad is fixed: any $\\phi$ with $\\psi = {family}$ "
                   "rebuilds $\\boldsymbol{R}_{if}$.")
        e.boxes = _ex1_boxes(a1["sigma"], chi, "free", value)
    e.solution = "\n\n".join(sol)
    e.figures = [("solution", figs["ex1"], "$RF_i$ (thin) and $RF_f$ (thick) in the world frame (grey).")]
    e.checks = checks["ex1"]
    out.append(e)
    # ---- 2
    e = Exercise(2, "A rolling cylinder")
    d2, T = d["ex2"], answers["ex2"]["wTc"]
    e.statement = (
        f"A cylinder of height $h = {_tex(d2['h'])}$ m and radius $r = {_tex(d2['r'])}$ m lies on the plane "
        "$(x_w, y_w)$ as in Fig. 1 of the exam: frame $RF_c$ at its centre $(h/2, 0, r)$, $z_c$ along $x_w$, "
        f"$x_c$ along $y_w$. It rolls without slipping by $d = {_tex(d2['d'])}$ m in the $y_w$ direction, then "
        f"turns by $\\vartheta = {_tex(d2['vartheta'])}$ about the original $z_w$ axis, then by "
        f"$\\varphi = {_tex(d2['varphi'])}$ about the current $z_c$ axis. Find ${{}}^w\\boldsymbol{{T}}_c$.")
    e.solution = (
        "With $\\alpha = -d/r$ (the roll turns the body clockwise about $z_c$), "
        "${}^w\\boldsymbol{T}_c = \\boldsymbol{T}_\\vartheta\\,{}^w\\boldsymbol{T}_c^{in}\\,\\boldsymbol{T}_d\\,"
        f"\\boldsymbol{{T}}_\\varphi = {_pmatrix(T)}$ (the turn about the fixed $z_w$ on the left, the motions "
        "about current axes on the right).")
    e.figures = [("statement", figs["ex2-rest"], "The cylinder at rest, with these $h$ and $r$."),
                 ("solution", figs["ex2-end"], "The cylinder in its final pose ${}^w\\boldsymbol{T}_c$.")]
    e.boxes = [("px", "x of O_c [m]", T[0][3], 4), ("py", "y of O_c [m]", T[1][3], 4),
               ("r11", "first entry, row 1 column 1", T[0][0], 4)]
    e.checks = checks["ex2"]
    out.append(e)
    # ---- 3
    e = Exercise(3, "A PPR planar robot")
    d3, a3 = d["ex3"], answers["ex3"]
    e.statement = (
        "The PPR planar robot of Fig. 2 of the exam (joint 1 slides along $y_w$, joint 2 along $x_w$, the last "
        f"link of length $L = {_tex(d3['L'])}$ m points along $y_w$ at $q_3 = 0$) has the direct kinematics "
        "$\\boldsymbol{p} = (q_2 - L\\sin q_3,\\ q_1 + L\\cos q_3)$ and the joint ranges "
        f"$q_1 \\in [{_tex(d3['q1_min'])}, {_tex(d3['q1_max'])}]$ m, "
        f"$q_2 \\in [{_tex(d3['q2_min'])}, {_tex(d3['q2_max'])}]$ m, "
        f"$q_3 \\in [{_tex(d3['q3_min'])}, {_tex(d3['q3_max'])}]$ rad. Sketch its primary workspace, locate the "
        "corner points of its boundary and compute its area.")
    rows = "\n".join(f"| $P_{{{k}}}$ | {_num(x)} | {_num(y)} | {p} |"
                     for k, ((x, y), p) in enumerate(zip(a3["vertices"], a3["pieces"]), start=1))
    V = np.array(a3["vertices"])
    e.solution = (
        "The workspace is the rectangle of $(q_2, q_1)$ swept by the arc that the tip describes for $q_3$ in "
        "its range (a Minkowski sum). Its boundary, counter-clockwise, from each corner point to the next:\n\n"
        "| point | $x_w$ [m] | $y_w$ [m] | piece to the next |\n|---|---|---|---|\n" + rows +
        f"\n\nIts area is ${_num(a3['area'])}$ m$^2$.")
    e.figures = [("solution", figs["ex3"], "The primary workspace, its corner points, and the rectangle of "
                                          "$(q_2, q_1)$ (dashed).")]
    e.boxes = [("area", "area [m²]", a3["area"], 3), ("xmax", "largest x_w reached [m]", float(V[:, 0].max()), 3),
               ("ymin", "smallest y_w reached [m]", float(V[:, 1].min()), 3)]
    e.checks = checks["ex3"]
    out.append(e)
    # ---- 4
    e = Exercise(4, "A gear transmission")
    d4, a4 = d["ex4"], answers["ex4"]
    e.statement = (
        f"In the transmission of Fig. 3 of the exam, the gears have radii $r_m = {_tex(d4['r_m'])}$, "
        f"$r_e = {_tex(d4['r_e'])}$, $r_l = {_tex(d4['r_l'])}$ cm; the encoder is on the middle gear's axis. "
        f"The motor inertia is $J_m = {sp.latex(sp.Float(_f(d4['J_m']), 3))}$ kg m$^2$. "
        "(a) What link inertia $J_l$ optimises the torque transmission? (b) With it, what is the link "
        f"acceleration for a motor torque $\\tau_m = {_tex(d4['tau_m'])}$ N m? (c) For a link resolution of "
        f"${_tex(d4['link_resolution_deg'])}^\\circ$, how many pulses per turn (with quadrature) must the "
        "encoder have, and how many lines its disc? (d) What is the average motor speed when the encoder counts "
        f"${_tex(d4['pulse_rate'])}$ pulses per second?")
    e.solution = (
        f"$n_{{me}} = r_e/r_m = {a4['n_me']:.6g}$, $n_{{el}} = r_l/r_e = {a4['n_el']:.6g}$, "
        f"$n = n_{{me}} n_{{el}} = r_l/r_m = {a4['n']:.6g}$. "
        f"(a) $J_l = J_m n^2 = {a4['J_l']:.6g}$ kg m$^2$. "
        f"(b) $\\ddot\\theta_l = \\tau_m / (2 n J_m) = {a4['ddtheta_l']:.6g}$ rad/s$^2$. "
        f"(c) $N = \\lceil 360 / (n_{{el}} \\Delta_l) \\rceil = {a4['N']}$ pulses per turn, "
        f"$N_e = \\lceil N/4 \\rceil = {a4['N_e']}$ lines. "
        f"(d) $\\dot\\theta_m = -n_{{me}}\\, \\dot\\theta_e = {a4['dtheta_m_turns']:.4g}$ turns/s "
        f"$= {a4['dtheta_m_rad']:.4g}$ rad/s (the encoder turns against the motor).")
    e.figures = [("statement", figs["ex4"], "The gear train with these radii (a gear too small to see is drawn "
                                          "enlarged, as its label says).")]
    e.boxes = [("J_l", "J_l [kg m²]", a4["J_l"], _decimals_for(a4["J_l"])),
               ("ddtheta_l", "link acceleration [rad/s²]", a4["ddtheta_l"], _decimals_for(a4["ddtheta_l"])),
               ("N", "N [pulses/turn]", float(a4["N"]), 0), ("N_e", "N_e [disc lines]", float(a4["N_e"]), 0),
               ("dtheta_m_rad", "motor speed [rad/s]", a4["dtheta_m_rad"], _decimals_for(a4["dtheta_m_rad"], 3))]
    e.checks = checks["ex4"]
    out.append(e)
    # ---- 5
    e = Exercise(5, "An RPPR spatial robot")
    d5, a5 = d["ex5"], answers["ex5"]
    listed = ", ".join(f"$\\boldsymbol{{r}}_{{d{k}}} = ({', '.join(_tex(t[c]) for c in ('p_x', 'p_y', 'p_z', 'alpha'))})$"
                       for k, t in enumerate(d5["targets"], start=1))
    e.statement = (
        "For the RPPR robot of Fig. 4 and Table 1 of the exam, with the task vector "
        "$\\boldsymbol{r} = (q_3 \\sin q_1 + L\\cos q_1 \\cos q_4,\\ -q_3\\cos q_1 + L \\sin q_1\\cos q_4,\\ "
        f"q_2 + L\\sin q_4,\\ q_4)$ and $L = {_tex(d5['L'])}$ m, solve the inverse kinematics for {listed} "
        "[m, m, m, rad]: every solution, or the singular or empty case.")
    lines = []
    for k, (t, a) in enumerate(zip(d5["targets"], a5), start=1):
        qs = ", ".join("$(" + ", ".join(_num(v) for v in q) + ")$" for q in a["solutions"])
        what = {"regular": f"two regular solutions $q^+$, $q^-$: {qs}",
                "singular-single": f"singular, one solution ($q_3 = 0$, on the cylinder): {qs}",
                "singular-infinite": "singular with infinitely many solutions: $q_1$ free, " +
                                     ", ".join(f"${n[0]}_{n[1]} = {_num(v)}$" for n, v in a["fixed"].items()),
                "none": "no solution: the target is inside the cylinder $p_x^2 + p_y^2 < L^2\\cos^2\\alpha$ "
                        "(outside the workspace)"}[a["kind"]]
        lines.append(f"- $\\boldsymbol{{r}}_{{d{k}}}$: {what}.")
    e.solution = ("$q_4 = \\alpha$, $q_2 = p_z - L\\sin\\alpha$, "
                  "$q_3 = \\pm\\sqrt{p_x^2 + p_y^2 - L^2\\cos^2\\alpha}$, "
                  "$q_1 = \\mathrm{ATAN2}\\{p_y L\\cos\\alpha + p_x q_3,\\ p_x L\\cos\\alpha - p_y q_3\\}$; "
                  "$q_3 = 0$ is singular. Units of $q$: [rad, m, m, rad].\n\n" + "\n".join(lines))
    e.figures = [("solution", figs["ex5"], "The targets seen from above, each with its singular cylinder "
                                          "of radius $L|\\cos\\alpha|$ (dashed); a hollow marker has no solution.")]
    kinds = ["regular", "singular-single", "singular-infinite", "none"]
    for k, a in enumerate(a5, start=1):
        # the same boxes whatever the case, so that they give nothing away
        e.boxes.append((f"kind{k}", f"r_d{k}: case", a["kind"], None))
        e.choices[f"kind{k}"] = kinds
        q1 = {"none": "none", "singular-infinite": "free"}.get(a["kind"])
        q3 = "none" if a["kind"] == "none" else None
        e.boxes.append((f"q1{k}", f"r_d{k}: q1 of q⁺ [rad] (or free, none)",
                        q1 or a["solutions"][0][0], 4))
        e.boxes.append((f"q3{k}", f"r_d{k}: q3 of q⁺ [m] (or none)",
                        q3 or (0.0 if a["kind"] == "singular-infinite" else a["solutions"][0][2]), 4))
    e.checks = checks["ex5"]
    out.append(e)
    return out


def markdown(variant, exercises, figure_dir="figures") -> tuple[str, str]:
    """statement.md and solution.md (plain Markdown with $math$)."""
    seed = variant["seed"]
    st = [f"# Practice variant, seed {seed}", "",
          f"New data for the five exercises of the Robotics 1 midterm of 22 November 2024 "
          f"(`./run variant --seed {seed}`).", ""]
    so = [f"# Practice variant, seed {seed}: solution", ""]
    for e in exercises:
        st += [f"## Exercise {e.number} — {e.title}", "", e.statement, ""]
        st += [f"![{c}]({figure_dir}/{f})" for role, f, c in e.figures if role == "statement"] + [""]
        so += [f"## Exercise {e.number} — {e.title}", "", e.solution, ""]
        so += [f"![{c}]({figure_dir}/{f})" for role, f, c in e.figures if role == "solution"] + [""]
        so += ["Checked independently:", ""] + [f"- {c}" for c in e.checks] + [""]
    return "\n".join(st), "\n".join(so)


def _html_escape(text: str) -> str:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace('"', "&quot;")


def page(variant, exercises, figure_dir: str, title: str | None = None) -> str:
    """The variant as a MyST page in the book's style."""
    seed = variant["seed"]
    p = f"p{seed}"
    out = [f"# {title or f'Practice set {seed}'}", "",
           f"New data for the five exercises of the exam, drawn by `./run variant --seed {seed}`: each answer "
           "is computed by the same functions as the chapters and verified by an independent route. Try each "
           "exercise, type your numbers in the boxes (a tick appears when a number is right to the decimals "
           "asked; a case is picked from its list), then open the solution.", ""]
    for e in exercises:
        label = f"{p}-ex{e.number}"
        out += [f"## Exercise {e.number} — {e.title}", "",
                f"```{{exercise}} {e.title}", f":label: {label}", ":nonumber:", "", e.statement, "```", ""]
        k = 0
        for role, f, caption in e.figures:
            k += 1
            e.__dict__.setdefault("fig_names", []).append((role, f, caption, f"{label}-fig-{k}", k))
        for role, f, caption, name, k in e.fig_names:
            if role == "statement":
                out += [f"{{ref}}`Fig. E{e.number}.{k} <{name}>` draws the data.", "",
                        f"```{{figure}} {figure_dir}/{f}", f":name: {name}", f":alt: {ALT[f]}", "",
                        f"Fig. E{e.number}.{k} — {caption}", "```", ""]
        out += ["```{raw} html", _boxes_html(label, e), "```", ""]
        out += [f"```{{solution-start}} {label}", ":class: dropdown", f":label: {label}-solution", "```", "",
                e.solution, ""]
        for role, f, caption, name, k in e.fig_names:
            if role == "solution":
                out += [f"{{ref}}`Fig. E{e.number}.{k} <{name}>` shows the result.", "",
                        f"```{{figure}} {figure_dir}/{f}", f":name: {name}", f":alt: {ALT[f]}", "",
                        f"Fig. E{e.number}.{k} — {caption}", "```", ""]
        out += ["Checked by an independent route:", ""] + [f"- {_md_escape(c)}" for c in e.checks] + [""]
        out += ["```{raw} html", _keys_html(label, e), "```", "", "```{solution-end}", "```", ""]
    return "\n".join(out)


#: Alt texts of the figures (what each shows, in words), by file name.
ALT = {"ex1-frames.png": "Three frames in 3D: the world frame in grey, RF_i thin and RF_f thick",
       "ex2-rest.png": "The cylinder lying on the ground at rest, with its frame RF_c at its centre",
       "ex2-end.png": "The cylinder in its final pose on the ground, with its frame RF_c",
       "ex3-workspace.png": "The primary workspace of the PPR robot, its corner points P1, P2, ... labelled, "
                            "over the dashed rectangle of the prismatic joints",
       "ex4-gears.png": "Three meshing gears, motor, middle (with the encoder) and link gear, with their radii",
       "ex5-targets.png": "Top view: each target point with its dashed singular circle of radius L |cos alpha|"}


def _md_escape(text: str) -> str:
    return text.replace("*", "\\*").replace("_", "\\_").replace("$", "\\$")


def _boxes_html(label, e) -> str:
    rows = []
    for key, text, value, dec in e.boxes:
        ident = f"{label}-{key}"
        if dec is None:
            opts = "".join(f'<option value="{o}">{o}</option>' for o in e.choices[key])
            field = (f'<select id="in-{ident}" data-answer="{ident}"><option value="">choose…</option>{opts}'
                     "</select>")
            asked = ""
        else:
            field = (f'<input id="in-{ident}" type="text" inputmode="decimal" autocomplete="off" spellcheck="false" '
                     f'size="10" data-answer="{ident}" data-decimals="{dec}">')
            asked = f' <span class="check-answer-asked">({dec} decimal{"s" if dec != 1 else ""})</span>' if dec \
                else ' <span class="check-answer-asked">(a whole number)</span>'
        rows.append(f'<div class="check-answer-row"><label for="in-{ident}">{_html_escape(text)}{asked}</label> '
                    f'{field} <span class="check-answer-verdict" aria-live="polite"></span></div>')
    return (f'<form class="check-answer" data-exercise="{label}" autocomplete="off">'
            f'<p class="check-answer-title">Check your answers</p>{"".join(rows)}</form>')


def _keys_html(label, e) -> str:
    keys = []
    for key, _, value, dec in e.boxes:
        v = value if isinstance(value, str) else repr(float(value))
        keys.append(f'<span class="answer-key" hidden data-key="{label}-{key}" data-value="{v}"></span>')
    return "".join(keys)


# ------------------------------------------------------------------ writing
def make(seed: int):
    """Draw, solve and check one variant: (variant, answers, checks)."""
    variant = draw(seed)
    answers = solve_all(variant)
    checks = check_all(variant, answers)
    return variant, answers, checks


def write_variant(seed: int, out: pathlib.Path) -> dict:
    t0 = time.perf_counter()
    variant, answers, checks = make(seed)
    t1 = time.perf_counter()
    if out.exists():
        shutil.rmtree(out)
    figs = figures(variant, answers, out / "figures")
    exercises = build(variant, answers, checks, figs)
    statement, solution = markdown(variant, exercises)
    (out / "statement.md").write_text(statement + "\n", encoding="utf-8")
    (out / "solution.md").write_text(solution + "\n", encoding="utf-8")
    (out / "page.md").write_text(page(variant, exercises, "figures") + "\n", encoding="utf-8")
    t2 = time.perf_counter()
    return {"variant": variant, "answers": answers, "checks": checks, "solve_check_s": t1 - t0,
            "write_s": t2 - t1}


def write_practice(folder: pathlib.Path, seeds=PRACTICE_SEEDS) -> None:
    """The book's Practice part: ``index.md`` and ``seed-N.md`` (+ ``seed-N/`` figures) per seed."""
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    (folder / ".gitignore").write_text("# generated by robotics1 variant --practice (./run build)\n*\n")
    items = []
    for seed in seeds:
        variant, answers, checks = make(seed)
        figs = figures(variant, answers, folder / f"seed-{seed}")
        exercises = build(variant, answers, checks, figs)
        (folder / f"seed-{seed}.md").write_text(page(variant, exercises, f"seed-{seed}") + "\n", encoding="utf-8")
        edges = "; ".join(f"Exercise {ex[-1]}: {n}" for ex, n in variant["notes"].items())
        items.append(f"- [Practice set {seed}](seed-{seed}.md) — {edges}.")
    (folder / "index.md").write_text("\n".join([
        "# Practice", "",
        "The five exercises again, with new data: each set is drawn by `./run variant --seed N` (the same "
        "data for the same seed, on any machine), solved by the functions the chapters use, and every answer "
        "verified by an independent route before the page is written. Some sets hold the edge cases the "
        "exam asks about: a singular RPY case, a target on the singular cylinder or outside the workspace.", "",
        "Each page works like a chapter: the statement and its figures first, the solutions hidden until you "
        "open them, and boxes that tell you at once, in the page and offline, whether a number you typed is "
        "right (to half a unit of the last decimal asked) without showing the answer.", "",
        *items, ""]), encoding="utf-8")


def main(argv=None, prog: str | None = None) -> int:
    """``robotics1 variant``: write one seeded variant, or the book's Practice part."""
    ap = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", type=int, help="the variant's seed (>= 0)")
    ap.add_argument("--out", type=pathlib.Path, help="default _build/variants/seed-N")
    ap.add_argument("--practice", type=pathlib.Path, metavar="DIR",
                    help=f"write the book's Practice part (seeds {PRACTICE_SEEDS}) into DIR")
    args = ap.parse_args(argv)
    if args.practice:
        t0 = time.perf_counter()
        write_practice(args.practice)
        print(f"practice pages for seeds {PRACTICE_SEEDS} in {args.practice} ({time.perf_counter() - t0:.1f} s)",
              file=sys.stderr)
        return 0
    if args.seed is None or args.seed < 0:
        ap.error("give --seed N (N >= 0) or --practice DIR")
    out = args.out or pathlib.Path("_build") / "variants" / f"seed-{args.seed}"
    try:
        info = write_variant(args.seed, out)
    except AssertionError as err:
        print(f"./run variant --seed {args.seed}: an independent check failed: {err}", file=sys.stderr)
        return 1
    n = sum(len(c) for c in info["checks"].values())
    print(f"seed {args.seed}: {n} independent checks passed; "
          + "; ".join(f"{ex}: {note}" for ex, note in info["variant"]["notes"].items()))
    print(f"wrote {out}/statement.md, solution.md, page.md, figures/ "
          f"(solve + check {info['solve_check_s']:.2f} s, text + figures {info['write_s']:.2f} s)")
    return 0

