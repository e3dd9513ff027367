r"""Exercise 4, specified: a gear train with an encoder.

Reductions, the matched link inertia, the link acceleration, the encoder's
counts per turn (with x4 quadrature) and disc lines, and the motor speed for
a count rate. Computed exactly by :func:`robotics1.models.gear_train.answers`,
printed as numbers.
"""

from __future__ import annotations

import math

import numpy as np

from ..models import gear_train
from .parse import as_float
from .grading import Alternative, Box, Group, value_box
from .text import PageText, decimals_for
from .spec import Answer, Control, Datum, Exercise, Grid, finite_number, hooks

#: the data each answer comes from (named when it overflows)
_SOURCES = {
    "n_me": ("r_e", "r_m"), "n_el": ("r_l", "r_e"), "n": ("r_l", "r_m"), "J_l": ("J_m", "r_l", "r_m"),
    "ddtheta_l": ("tau_m", "J_m", "r_l", "r_m"), "N": ("link_resolution_deg", "r_l", "r_e"),
    "N_e": ("link_resolution_deg", "r_l", "r_e"),
    "dtheta_m_turns": ("pulse_rate", "link_resolution_deg", "r_m", "r_e"),
    "dtheta_m_rad": ("pulse_rate", "link_resolution_deg", "r_m", "r_e"),
}


def draw(rng, edge: bool):
    """New data, each datum from its grid (the link resolution from five round values)."""
    data = {}
    for d in SPEC.data:
        data[d.key] = str(rng.choice(list(RESOLUTIONS))) if d.key == "link_resolution_deg" else d.grid.draw(rng)
    return data, None


#: the link resolutions [deg] practice variants draw from
RESOLUTIONS = ("0.005", "0.01", "0.02", "0.05", "0.1")


def compute(r_m, r_e, r_l, J_m, tau_m, link_resolution_deg, pulse_rate):
    """The answers (exact, then as numbers), and the model's exact answers."""
    a = gear_train.answers(r_m, r_e, r_l, J_m, tau_m, link_resolution_deg, pulse_rate)   # exact data: exact
    data = dict(r_m=r_m, r_e=r_e, r_l=r_l, J_m=J_m, tau_m=tau_m, link_resolution_deg=link_resolution_deg,
                pulse_rate=pulse_rate)
    return {name: finite_number(a[name], name, keys, data) for name, keys in _SOURCES.items()}, a


#: the statement (:attr:`robotics1.exam.spec.Exercise.statement`)
STATEMENT = (
    "In the transmission of Fig. 3 of the exam, the gears have radii $r_m = <<r_m>>$, "
    "$r_e = <<r_e>>$, $r_l = <<r_l>>$ cm; the encoder is on the middle gear's axis. "
    "The motor inertia is $J_m = <<J_m>>$ kg m$^2$. "
    "(a) What link inertia $J_l$ optimises the torque transmission? (b) With it, what is the link "
    "acceleration for a motor torque $\\tau_m = <<tau_m>>$ N m? (c) For a link resolution of "
    "$<<link_resolution_deg>>^\\circ$, how many pulses per turn (with quadrature) must the "
    "encoder have, and how many lines its disc? (d) What is the average motor speed when the encoder counts "
    "$<<pulse_rate>>$ pulses per second?")


def texts(d: dict, a: dict, result, figs: dict):
    """This exercise's page text: :attr:`robotics1.exam.spec.Exercise.texts`."""
    e = PageText(4, "A gear transmission")
    a4 = a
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
    return e


def check(d: dict, a: dict, exact) -> list:
    """The answers verified from equal pitch-circle arcs, a scan over the reduction and the
    encoder's definition (independent of the package)."""
    from .parse import close

    r_m, r_e, r_l, J_m, tau, res, rate = (as_float(d[k]) for k in SPEC.keys)
    th_m = 1.0
    th_e = -r_m * th_m / r_e          # equal arc lengths, opposite senses
    th_l = -r_e * th_e / r_l
    n = th_m / th_l
    close([a["n_me"], a["n_el"], a["n"]], [-th_m / th_e, -th_e / th_l, n], 1e-12 * max(1, n), "reductions")
    grid = np.linspace(0.5 * n, 1.5 * n, 20001)
    acc = tau / (J_m * grid + a["J_l"] / grid)
    assert abs(grid[np.argmax(acc)] - n) <= 1e-3 * n, "the matched inertia does not maximise the acceleration"
    close(a["ddtheta_l"], acc.max(), 1e-9 * acc.max(), "acceleration")
    step = lambda N: 360 / N * abs(th_l / th_e)   # noqa: E731  link degrees per count
    assert step(a["N"]) <= res * (1 + 1e-12) and step(a["N"] - 1) > res, "N is not the least count"
    assert 4 * a["N_e"] >= a["N"] > 4 * (a["N_e"] - 1), "disc lines"
    close(a["dtheta_m_turns"], rate / a["N"] * th_m / th_e, 1e-12, "motor speed")
    return ["reductions from equal pitch-circle arcs of meshing gears (senses alternate)",
            "J_l maximises the link acceleration over the reduction (scan, 1e-3), acceleration equal to 1e-9",
            f"N = {a['N']} counts resolve {res} deg on the link, {a['N'] - 1} do not; N_e = ceil(N/4)",
            "motor speed from counts per second through the arc ratios"]


#: The hints of this exercise's near misses, by name (read by the Practice pages' script too:
#: :func:`robotics1.jsgen.grading_tables`).
HINTS = {
    "J_l_n": r"$J_l$ is $J_m n^2$, not $J_m n$: the inertia seen through a reduction $n$ grows with its square.",
    "J_l_divided": r"The link side sees the motor's inertia multiplied by $n^2$, not divided: $J_l = n^2 J_m$.",
    "J_l_n_me": r"$n_{me}^2$ only: the reduction is the whole train's, $n = n_{me} n_{el} = r_l/r_m$.",
    "acc_link_inertia": r"The motor drives $J_m$ and the link's $J_l/n^2 = J_m$ too: the inertia at the "
                        r"motor is $2 J_m$.",
    "acc_times_n": r"The link turns $n$ times slower than the motor: divide by $n$, not multiply.",
    "acc_motor": r"That is the motor's acceleration: the link's is $n$ times smaller.",
    "N_link": r"The encoder is on the middle gear, which turns $1/n_{el}$ times the link: "
              r"$N = \lceil 360 / (n_{el} \Delta_l) \rceil$.",
    "N_inverse": r"$n_{el}$ the other way round: the middle gear turns $1/n_{el}$ times the link.",
    "N_round": "Round up: the resolution must be at least as fine as asked.",
    "N_e_quadrature": r"Quadrature counts 4 edges per line: $N_e = \lceil N/4 \rceil$.",
    "N_e_round": r"Round up: a line less would not give $N$ pulses.",
    "speed_sign": r"The encoder's gear turns against the motor's: $\dot\theta_m = -n_{me} \dot\theta_e$.",
    "speed_turns": r"That is in turns per second: rad/s asked, one turn is $2\pi$ rad.",
}
#: The significant digits a box asks of each answer that is not a count (its decimals: decimals_for)
SIGNIFICANT = {"J_l": 4, "ddtheta_l": 4, "dtheta_m_rad": 3}
#: The slack of rounding a count up (N is a whole number: a computed 360/res a few roundings above
#: an integer is that integer)
COUNT_SLACK = 1e-9


def grading(d: dict, a: dict, result) -> tuple:
    """This exercise's answer key (:func:`robotics1.exam.grading.answer_key`): the five answers of
    the exam's questions, with the near misses of the usual mistakes."""
    J_m, tau, res = (as_float(d[k]) for k in ("J_m", "tau_m", "link_resolution_deg"))
    n, n_me, n_el = a["n"], a["n_me"], a["n_el"]
    up = lambda x: float(math.ceil(x - COUNT_SLACK))   # noqa: E731
    rows = [("J_l", "$J_l$ [kg m²]", a["J_l"], decimals_for(a["J_l"], SIGNIFICANT["J_l"]), [
                (J_m * n, HINTS["J_l_n"]), (J_m / n ** 2, HINTS["J_l_divided"]), (J_m * n_me ** 2, HINTS["J_l_n_me"])]),
            ("ddtheta_l", r"link acceleration $\ddot\theta_l$ [rad/s²]", a["ddtheta_l"],
             decimals_for(a["ddtheta_l"], SIGNIFICANT["ddtheta_l"]), [
                (tau / (n * J_m), HINTS["acc_link_inertia"]), (tau * n / (2 * J_m), HINTS["acc_times_n"]),
                (tau / (2 * J_m), HINTS["acc_motor"])]),
            ("N", "$N$ [pulses/turn]", float(a["N"]), 0, [
                (up(360 / res), HINTS["N_link"]), (up(360 * n_el / res), HINTS["N_inverse"]),
                (float(a["N"]) - 1, HINTS["N_round"])]),
            ("N_e", "$N_e$ [disc lines]", float(a["N_e"]), 0, [
                (float(a["N"]), HINTS["N_e_quadrature"]), (float(a["N_e"]) - 1, HINTS["N_e_round"])]),
            ("dtheta_m_rad", r"motor speed $\dot\theta_m$ [rad/s]", a["dtheta_m_rad"],
             decimals_for(a["dtheta_m_rad"], SIGNIFICANT["dtheta_m_rad"]), [
                (-a["dtheta_m_rad"], HINTS["speed_sign"]), (a["dtheta_m_turns"], HINTS["speed_turns"])])]
    return tuple(Group(k, label, (Box(k, label, dec),), (Alternative((value_box(k, v),)),),
                       tuple(Alternative((value_box(k, m),), hint) for m, hint in misses))
                 for k, label, v, dec, misses in rows)


SPEC = Exercise(
    key="ex4",
    statement=STATEMENT,
    title="A gear transmission with an encoder",
    data=(
        Datum("r_m", "the motor gear's radius", "cm", "r_m", assume="> 0", grid=Grid(0.5, 2.0, 0.5)),
        Datum("r_e", "the middle gear's radius", "cm", "r_e", assume="> 0", grid=Grid(10, 60, 5)),
        Datum("r_l", "the link gear's radius", "cm", "r_l", assume="> 0", grid=Grid(5, 40, 5)),
        Datum("J_m", "the motor inertia", "kg m^2", "J_m", assume="> 0", grid=Grid(1e-4, 20e-4, 0.5e-4)),
        Datum("tau_m", "the motor torque", "N m", r"\tau_m", grid=Grid(0.5, 10, 0.5)),
        Datum("link_resolution_deg", "the link resolution", "deg", r"\Delta\theta_l", assume="> 0"),
        Datum("pulse_rate", "a count rate", "pulses/s", "f", assume=">= 0", grid=Grid(50, 1000, 50)),
    ),
    answers=(
        Answer("n_me", "the reduction from the motor to the middle gear", "", "n_{me}"),
        Answer("n_el", "the reduction from the middle gear to the link", "", "n_{el}"),
        Answer("n", "the reduction from the motor to the link", "", "n"),
        Answer("J_l", "the link inertia matched to the motor", "kg m^2", "J_l"),
        Answer("ddtheta_l", "the link acceleration", "rad/s^2", r"\ddot\theta_l"),
        Answer("N", "the encoder's counts per turn (x4 quadrature)", "pulses/turn", "N"),
        Answer("N_e", "the encoder disc's lines", "disc lines", "N_e"),
        Answer("dtheta_m_turns", "the motor speed", "turns/s", r"\dot\theta_m", short="dtheta_m"),
        Answer("dtheta_m_rad", "the motor speed", "rad/s", r"\dot\theta_m", short="dtheta_m"),
    ),
    controls=(
        Control("r_m", "r_m [cm]", lo=0.25, hi=5, step=0.25, datum="r_m"),
        Control("r_e", "r_e [cm]", lo=5, hi=60, step=1, datum="r_e"),
        Control("r_l", "r_l [cm]", lo=2, hi=40, step=1, datum="r_l"),
        Control("J_m_1e4", "J_m [1e-4]", lo=1, hi=20, step=0.1, datum="J_m", scale=1e4),
        Control("tau_m", "tau_m [Nm]", lo=0.5, hi=20, step=0.5, datum="tau_m"),
        Control("link_resolution", "res. [deg]", "logslider", lo=-3, hi=0, step=0.1, datum="link_resolution_deg"),
        Control("pulse_rate", "pulses/s", lo=0, hi=2000, step=10, datum="pulse_rate"),
    ),
    **hooks(globals()),
    package_names={"radius 0": "r_m", "radius 1": "r_e", "radius 2": "r_l",
                   "encoder_per_link": "n_el"},
)
