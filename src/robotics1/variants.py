"""Seeded practice variants of the exam: ``./run variant --seed N``.

Draws new data for the five exercises from :class:`robotics1.exam.prng.Rng` seeded
with ``N`` (the same draws as the Practice page's "New data" in the browser),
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
(Markdown with inline math), ``page.md`` (the same as a page in the book's style:
exercise statements, solutions in dropdowns, answer boxes checked in the
page) and ``figures/``. ``--practice DIR`` writes the book's Practice part
instead: one page per seed of ``PRACTICE_SEEDS``, an index, and the page that
draws a new set in the browser (:func:`new_set_page`) (``./run build`` calls it
for ``book/practice``).
"""

from __future__ import annotations

import argparse
import pathlib
import re
import shutil
import sys
import time

import numpy as np

from robotics1 import exam
from robotics1.exam import grading
from robotics1.exam.prng import SEED_LIMIT, Rng
from robotics1.exam.parse import as_float

#: The seeds of the book's Practice part (each page: ``./run variant --seed N``).
PRACTICE_SEEDS = (1, 2, 3)
#: how often an exercise gets an edge case
EDGE_RATE = 1 / 3
#: the exercises that may get one (whether each does is drawn first, in this order)
EDGE_EXERCISES = ("ex1", "ex2", "ex3")
#: dpi of the variants' figures: their smallest text (9 pt) is 12.5 px at natural size, over the
#: chapters' 11 CSS px; palette PNGs keep a page's six figures near 0.2 MB
FIG_DPI = 100


# ------------------------------------------------------------------ drawing, solving, checking
def draw(seed: int) -> dict:
    """The data of every exercise for ``seed`` (values as exact strings) and the edge cases drawn.

    One :class:`robotics1.exam.prng.Rng` seeded with ``seed`` draws, in this order: whether Exercises 1, 2 and 3
    get an edge case (each with probability ``EDGE_RATE``), then each exercise's data by
    its specification's ``draw`` (:mod:`robotics1.exam.ex1` ... ``ex5``), from the grids its
    data name."""
    rng = Rng(seed)
    edge = {ex: bool(rng.random() < EDGE_RATE) for ex in EDGE_EXERCISES}
    data, notes = {}, {}
    for ex, spec in exam.EXERCISES.items():
        data[ex], note = spec.draw(rng, edge.get(ex, False))
        if note:
            notes[ex] = note
    return {"seed": seed, "data": data, "notes": notes}


def _ex5_data(L, target):
    return dict(L=L, **target)


def solve_all(variant: dict) -> dict:
    """Every exercise solved (:func:`robotics1.exam.solution`): a ``Solution`` per exercise,
    a list of them for Exercise 5's targets."""
    d = variant["data"]
    out = {ex: exam.solution(ex, d[ex]) for ex in ("ex1", "ex2", "ex3", "ex4")}
    out["ex5"] = [exam.solution("ex5", _ex5_data(d["ex5"]["L"], t)) for t in d["ex5"]["targets"]]
    return out


def answers_of(solutions: dict) -> dict:
    """The answers (JSON-ready) of :func:`solve_all`'s solutions."""
    return {ex: ([s.answers for s in sol] if isinstance(sol, list) else sol.answers) for ex, sol in solutions.items()}


def check_all(variant: dict, solutions: dict) -> dict:
    """Verify every answer by its exercise's independent route; what was checked, per exercise."""
    d = variant["data"]
    out = {ex: solutions[ex].check(d[ex]) for ex in ("ex1", "ex2", "ex3", "ex4")}
    out["ex5"] = [f"target {k} {line}" for k, (t, s) in enumerate(zip(d["ex5"]["targets"], solutions["ex5"]), 1)
                  for line in s.check(_ex5_data(d["ex5"]["L"], t))]
    return out


def _f(text) -> float:
    return as_float(text)


# ------------------------------------------------------------------ figures
def _save(fig, path, dpi=FIG_DPI):
    """The figure as a palette PNG that says its smallest text size (as the chapters' figures do:
    :func:`robotics1.plotting.pngmeta.figure_png`), so that the browser tests can check it."""
    import matplotlib.pyplot as plt

    from robotics1.plotting.pngmeta import figure_png, palette_png

    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(palette_png(figure_png(fig, dpi=dpi, metadata={"Software": None})))
    plt.close(fig)


def figures(variant: dict, solutions: dict, folder: pathlib.Path, dpi: int = FIG_DPI) -> dict:
    """Draw the variant's figures into ``folder`` (at ``dpi``); their file names by role."""
    from robotics1.plotting.frames import make_3d_axes, plot_cylinder, plot_frame, plot_ground
    from robotics1.plotting.gears import plot_gear_train
    from robotics1.plotting.robots import plot_boundary
    import matplotlib.pyplot as plt

    from robotics1.models.gear_train import gear_train
    from robotics1.models.rolling_cylinder import initial_pose
    from robotics1.models.rppr_robot import ws1_radius

    d, answers = variant["data"], answers_of(solutions)
    names = {}
    # Exercise 1 (solution): RF_i and RF_f
    fig = plt.figure(figsize=(4.4, 3.6))
    ax = make_3d_axes(fig.add_subplot(projection="3d"), limits=1.1, elev=22, azim=-55)
    plot_frame(np.eye(3), ax=ax, label="w", colors=("0.6", "0.6", "0.6"), linewidth=1.0)
    plot_frame(np.array(answers["ex1"]["R_i"]), ax=ax, label="i", linewidth=1.5)
    plot_frame(np.array(answers["ex1"]["R_f"]), ax=ax, label="f", linewidth=2.5)
    fig.tight_layout()
    _save(fig, folder / "ex1-frames.png", dpi)
    names["ex1"] = "ex1-frames.png"
    # Exercise 2: the cylinder at rest (statement) and at the end (solution)
    h, r = _f(d["ex2"]["h"]), _f(d["ex2"]["r"])
    T_end = np.array(answers["ex2"]["wTc"])
    for role, T in (("rest", None), ("end", T_end)):
        T_rest = np.asarray(initial_pose(h, r), dtype=float)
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
        _save(fig, folder / f"ex2-{role}.png", dpi)
        names[f"ex2-{role}"] = f"ex2-{role}.png"
    # Exercise 3 (solution): the workspace with its vertices
    fig, ax = plt.subplots(figsize=(5.2, 4.2))
    plot_boundary(solutions["ex3"].result, ax=ax, color="gold", fontsize=10)
    q1m, q1M, q2m, q2M = (_f(d["ex3"][k]) for k in ("q1_min", "q1_max", "q2_min", "q2_max"))
    ax.add_patch(plt.Rectangle((q2m, q1m), q2M - q2m, q1M - q1m, fill=False, ls="--", color="0.4"))
    ax.set(xlabel="$x_w$ [m]", ylabel="$y_w$ [m]")
    fig.tight_layout()
    _save(fig, folder / "ex3-workspace.png", dpi)
    names["ex3"] = "ex3-workspace.png"
    # Exercise 4 (statement): the gear train with its radii
    fig, ax = plt.subplots(figsize=(5.6, 3.0))
    train = gear_train(*(_f(d["ex4"][k]) for k in ("r_m", "r_e", "r_l")))
    plot_gear_train(train, ax=ax)
    fig.tight_layout()
    _save(fig, folder / "ex4-gears.png", dpi)
    names["ex4"] = "ex4-gears.png"
    # Exercise 5 (solution): the targets seen from above, with the singular cylinders
    fig, ax = plt.subplots(figsize=(4.6, 4.0))
    L5 = _f(d["ex5"]["L"])
    lim = 0.5
    for k, t in enumerate(d["ex5"]["targets"], start=1):
        px, py, al = _f(t["p_x"]), _f(t["p_y"]), _f(t["alpha"])
        rad = ws1_radius(al, L5)
        color = f"C{k - 1}"
        ax.add_patch(plt.Circle((0, 0), rad, fill=False, color=color, ls="--", lw=1.2))
        ax.plot(px, py, "o", color=color, ms=7, mfc="none" if answers["ex5"][k - 1]["kind"] == "none" else color)
        ax.annotate(f"$r_{{d{k}}}$", (px, py), xytext=(5, 5), textcoords="offset points", color=color)
        lim = max(lim, abs(px), abs(py), rad)
    ax.plot(0, 0, "k+")
    ax.set(xlim=(-1.2 * lim, 1.2 * lim), ylim=(-1.2 * lim, 1.2 * lim), aspect="equal", xlabel="$x_0$ [m]",
           ylabel="$y_0$ [m]")
    fig.tight_layout()
    _save(fig, folder / "ex5-targets.png", dpi)
    names["ex5"] = "ex5-targets.png"
    return names


# ------------------------------------------------------------------ text
def build(variant: dict, solutions: dict, checks: dict, figs: dict) -> list:
    """The five exercises of the variant as text: each specification's ``texts``, with its checks."""
    d, answers = variant["data"], answers_of(solutions)
    out = []
    for ex, spec in exam.EXERCISES.items():
        sol = solutions[ex]
        result = [s.result for s in sol] if isinstance(sol, list) else sol.result
        e = spec.texts(d[ex], answers[ex], result, figs)
        e.statement = spec.statement_of(d[ex])
        e.checks = checks[ex]
        e.key = grading.key_of(ex, d[ex], sol)
        out.append(e)
    return out


def markdown(variant, exercises, figure_dir="figures") -> tuple[str, str]:
    """statement.md and solution.md (plain Markdown with inline math)."""
    seed = variant["seed"]
    title = variant.get("title") or f"Practice variant, seed {seed}"
    intro = (f"The five exercises of the Robotics 1 midterm of 22 November 2024 with {variant['source']}."
             if variant.get("source") else f"New data for the five exercises of the Robotics 1 midterm of "
             f"22 November 2024 (`./run variant --seed {seed}`).")
    st = [f"# {title}", "", intro, ""]
    so = [f"# {title}: solution", ""]
    for e in exercises:
        st += [f"## Exercise {e.number} — {e.title}", "", e.statement, ""]
        st += [f"![{c}]({figure_dir}/{f})" for role, f, c in e.figures if role == "statement"] + [""]
        so += [f"## Exercise {e.number} — {e.title}", "", e.solution, ""]
        so += [f"![{c}]({figure_dir}/{f})" for role, f, c in e.figures if role == "solution"] + [""]
        so += ["Checked independently:", ""] + [f"- {check_markdown(c)}" for c in e.checks] + [""]
    return "\n".join(st), "\n".join(so)


def page(variant, exercises, figure_dir: str, title: str | None = None) -> str:
    """The variant as a MyST page in the book's style."""
    seed = variant["seed"]
    p = f"p{seed}"
    intro = (f"The five exercises of the exam with {variant['source']}" if variant.get("source")
             else f"New data for the five exercises of the exam, drawn by `./run variant --seed {seed}`")
    out = [f"# {title or variant.get('title') or f'Practice set {seed}'}", "",
           f"{intro}: each answer "
           "is computed by the same functions as the chapters and verified by an independent route. Try each "
           "exercise, type your numbers in the boxes (a tick appears when a number is right to the decimals "
           "asked; a case is picked from its list; every correct alternative counts, and a wrong group of boxes "
           "gets a hint), then open the solution.", ""]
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
                *_steps_markdown(e.solution), ""]
        for role, f, caption, name, k in e.fig_names:
            if role == "solution":
                out += [f"{{ref}}`Fig. E{e.number}.{k} <{name}>` shows the result.", "",
                        f"```{{figure}} {figure_dir}/{f}", f":name: {name}", f":alt: {ALT[f]}", "",
                        f"Fig. E{e.number}.{k} — {caption}", "```", ""]
        out += ["Checked by an independent route:", ""] + [f"- {check_markdown(c)}" for c in e.checks] + [""]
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


_GREEK = ("vartheta", "varphi", "sigma", "alpha", "theta", "phi", "psi", "chi")
_SYMBOL = re.compile(r"\b(?:([A-Za-z])_([A-Za-z]+)(\^T)?|R([xyz])(?=\()|(" + "|".join(_GREEK) + r"))\b")


def check_markdown(text: str, escape: bool = True) -> str:
    """An independent check's words (as ``./run variant`` prints them) as Markdown whose symbols
    are math: ``R_if`` and ``R_f^T`` subscripted, ``Rz(...)`` an elementary rotation, Greek names
    as letters; the rest escaped for MyST (``escape``; the answer key's own HTML takes it as is).

    >>> print(check_markdown("R = Rz(vartheta) R_in and R_i R_f^T = I, to 3e-16"))
    R = $R_z$($\\vartheta$) $R_{in}$ and $R_{i}$ $R_{f}^T$ = I, to 3e-16
    """
    plain = _md_escape if escape else (lambda t: t)   # noqa: E731
    out, last = [], 0
    for m in _SYMBOL.finditer(text):
        out.append(plain(text[last:m.start()]))
        letter, sub, transposed, axis, greek = m.groups()
        if greek:
            out.append(f"$\\{greek}$")
        elif axis:
            out.append(f"$R_{axis}$")
        else:
            out.append(f"${letter}_{{{sub}}}{transposed or ''}$")
        last = m.end()
    out.append(plain(text[last:]))
    return "".join(out)


def _steps_markdown(solution: str) -> list[str]:
    """A solution of several paragraphs as one closed drop-down per step, so that a reader can
    open it one step at a time (a single paragraph stays as it is)."""
    steps = [p for p in solution.split("\n\n") if p.strip()]
    if len(steps) < 2:
        return [solution]
    out = []
    for k, step in enumerate(steps, start=1):
        out += [f"::::{{dropdown}} Step {k} of {len(steps)}", ":class-container: practice-step", "", step, "::::", ""]
    return out


def _md_escape(text: str) -> str:
    return text.replace("*", "\\*").replace("_", "\\_").replace("$", "\\$")


def _boxes_html(label, e) -> str:
    """The form of an exercise's answer boxes: ``_static/check-answer.js`` builds its boxes from the
    answer key (:meth:`~robotics1.exam.grading.AnswerKey.to_json`: its groups and boxes); without
    JavaScript it says so."""
    return (f'<form class="check-answer" data-exercise="{label}" autocomplete="off">'
            '<p class="check-answer-note">The answer boxes are made by JavaScript in your browser, which is off '
            'or has not run: compare with the solution below.</p></form>')


def _keys_html(label, e) -> str:
    """The answer key, as the page's script reads it (inside the closed solution; ``</`` escaped)."""
    text = e.key.dumps().replace("</", "<\\/")
    return f'<script type="application/json" class="answer-key" data-exercise="{label}">{text}</script>'


# ------------------------------------------------------------------ writing
def make(seed: int):
    """Draw, solve and check one variant: (variant, solutions, checks)."""
    variant = draw(seed)
    solutions = solve_all(variant)
    checks = check_all(variant, solutions)
    return variant, solutions, checks


def write_variant(seed: int | None, out: pathlib.Path, variant: dict | None = None) -> dict:
    """Write the variant of ``seed`` (or the ``variant`` given, e.g. the exam's,
    :func:`robotics1.paper.exam_variant`), solved and checked, into ``out``."""
    t0 = time.perf_counter()
    if variant is None:
        variant, solutions, checks = make(seed)
    else:
        solutions = solve_all(variant)
        checks = check_all(variant, solutions)
    t1 = time.perf_counter()
    if out.exists():
        shutil.rmtree(out)
    figs = figures(variant, solutions, out / "figures")
    exercises = build(variant, solutions, checks, figs)
    statement, solution = markdown(variant, exercises)
    (out / "statement.md").write_text(statement + "\n", encoding="utf-8")
    (out / "solution.md").write_text(solution + "\n", encoding="utf-8")
    (out / "page.md").write_text(page(variant, exercises, "figures") + "\n", encoding="utf-8")
    t2 = time.perf_counter()
    return {"variant": variant, "answers": answers_of(solutions), "solutions": solutions, "checks": checks, "solve_check_s": t1 - t0,
            "write_s": t2 - t1}


def write_practice(folder: pathlib.Path, seeds=PRACTICE_SEEDS) -> None:
    """The book's Practice part: ``index.md`` and ``seed-N.md`` (+ ``seed-N/`` figures) per seed."""
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    (folder / ".gitignore").write_text("# generated by robotics1 variant --practice (./run build)\n*\n")
    items, titles = [], None
    for seed in seeds:
        variant, solutions, checks = make(seed)
        figs = figures(variant, solutions, folder / f"seed-{seed}")
        exercises = build(variant, solutions, checks, figs)
        titles = titles or [(f"ex{e.number}", f"Exercise {e.number} — {e.title}") for e in exercises]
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
        "open them, and boxes that tell you at once, in the page and offline, whether what you typed is "
        "right (to half a unit of the last decimal asked) without showing the answer. Every correct answer "
        "counts: either solution of an inverse problem, in either order, angles modulo 2π, any member of a "
        "singular family; a wrong group of boxes gets a hint on the step that most likely went wrong.", "",
        *items, "",
        "Or draw a new set in the page, as many as you like: [A new set](new.md).", ""]), encoding="utf-8")
    (folder / "new.md").write_text(new_set_page(titles) + "\n", encoding="utf-8")


def new_set_page(titles) -> str:
    """The Practice page that draws a set in the browser (``_ext/static/play/practice.js``:
    ``R1DRAW.draw`` and ``R1PRACTICE``): its headings and the places the script fills, each with
    what it shows without JavaScript. ``titles``: (exercise, heading) of the five exercises."""
    stand_in = ("<p class=\"r1-newset-note\">This part is drawn by JavaScript in your browser, which is off "
                "or has not run: the practice sets of this book hold fixed data, and "
                "<code>./run variant --seed N</code> draws any set.</p>")
    parts = ["# A new set, drawn in your browser", "",
             "New data for the five exercises, drawn here, offline, by the same generator as "
             "`./run variant --seed N` (the same data for the same seed, in the page and on any machine): "
             "angles on grids such as $k\\pi/12$, lengths on grids of 5 or 10 cm, and now and then an edge case. "
             "The seed is in the page's address: keep it, or share it, to come back to the same set. Solve each "
             "exercise on paper and type your numbers in its boxes (a tick appears when a number is right to "
             "the decimals asked; every correct alternative counts, and a wrong group of boxes gets a hint "
             "naming the step to look at again), then open its solution, one step at a time (computed in the "
             "page by the JavaScript generated from the book's formulas, and printed as `./run solve` "
             "prints them).", "",
             "```{raw} html", f"<div class=\"r1-newset\">{stand_in}</div>", "```", ""]
    for ex, heading in titles:
        parts += [f"## {heading}", "", "```{raw} html",
                  f"<div class=\"r1-newset-exercise\" data-exercise=\"{ex}\"></div>", "```", ""]
    return "\n".join(parts)


def main(argv=None, prog: str | None = None) -> int:
    """``robotics1 variant``: write one seeded variant (or the exam's own data, ``--exam``), with
    ``--pdf`` also its exam paper and answer key (:mod:`robotics1.paper`); or the book's Practice part."""
    ap = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", type=int, help="the variant's seed (0 <= N < 2**53)")
    ap.add_argument("--exam", action="store_true",
                    help="the exam's own data (the package's data file) instead of a seed's; "
                         "default --out _build/variants/exam")
    ap.add_argument("--out", type=pathlib.Path, help="default _build/variants/seed-N")
    ap.add_argument("--pdf", action="store_true",
                    help="also print exam.pdf (the paper: header, statements, figures; no answers) and "
                         "answers.pdf (the key: every answer, the classes, the key steps) into the same folder "
                         "(Chromium, playwright and the local MathJax)")
    ap.add_argument("--date", help="the date printed on a practice paper (default: a blank line to fill in)")
    ap.add_argument("--practice", type=pathlib.Path, metavar="DIR",
                    help=f"write the book's Practice part (seeds {PRACTICE_SEEDS}) into DIR")
    args = ap.parse_args(argv)
    if args.practice:
        t0 = time.perf_counter()
        write_practice(args.practice)
        print(f"practice pages for seeds {PRACTICE_SEEDS} in {args.practice} ({time.perf_counter() - t0:.1f} s)",
              file=sys.stderr)
        return 0
    if args.exam and args.seed is not None:
        ap.error("give --seed N or --exam, not both")
    if not args.exam and (args.seed is None or not 0 <= args.seed < SEED_LIMIT):
        ap.error(f"give --seed N (0 <= N < 2**53 = {SEED_LIMIT}), --exam or --practice DIR")
    if args.date and (args.exam or not args.pdf):
        ap.error("--date is for a practice paper: with --seed N --pdf (the exam's paper has its own date)")
    name = "exam" if args.exam else f"seed-{args.seed}"
    what = "./run variant --exam" if args.exam else f"./run variant --seed {args.seed}"
    out = args.out or pathlib.Path("_build") / "variants" / name
    if args.pdf:
        from . import paper

        try:
            paper.require()        # before any work: what is missing, named
        except paper.PaperError as err:
            print(f"{what} --pdf: {err}", file=sys.stderr)
            return 2
    try:
        if args.exam:
            from .paper import exam_variant

            info = write_variant(None, out, exam_variant())
        else:
            info = write_variant(args.seed, out)
    except AssertionError as err:
        print(f"{what}: an independent check failed: {err}", file=sys.stderr)
        return 1
    n = sum(len(c) for c in info["checks"].values())
    notes = "; ".join(f"{ex}: {note}" for ex, note in info["variant"]["notes"].items())
    print(f"{'the exam' if args.exam else f'seed {args.seed}'}: {n} independent checks passed"
          + (f"; {notes}" if notes else ""))
    print(f"wrote {out}/statement.md, solution.md, page.md, figures/ "
          f"(solve + check {info['solve_check_s']:.2f} s, text + figures {info['write_s']:.2f} s)")
    if args.pdf:
        t0 = time.perf_counter()
        try:
            printed = paper.write_paper(info["variant"], info["solutions"], info["checks"], out, date=args.date)
        except paper.PaperError as err:
            print(f"{what} --pdf: {err}", file=sys.stderr)
            return 1
        print(f"wrote {out}/exam.pdf ({printed['exam.pdf']['pages']} pages) and {out}/answers.pdf "
              f"({printed['answers.pdf']['pages']} pages), their pages in {out}/paper/ "
              f"({time.perf_counter() - t0:.1f} s)")
    return 0
