r"""Exercise 4, specified: a gear train with an encoder.

Reductions, the matched link inertia, the link acceleration, the encoder's
counts per turn (with x4 quadrature) and disc lines, and the motor speed for
a count rate. Computed exactly by :func:`robotics1.models.gear_train.answers`,
printed as numbers.
"""

from __future__ import annotations

import numpy as np

from ..models import gear_train
from .spec import Answer, Control, Datum, Exercise, Grid, finite_number

#: the answers, each with the model's label and the data it comes from (named when it overflows)
_FROM_MODEL = (
    ("n_me", "n_me", ("r_e", "r_m")), ("n_el", "n_el", ("r_l", "r_e")), ("n", "n", ("r_l", "r_m")),
    ("J_l", "J_l [kg m^2]", ("J_m", "r_l", "r_m")),
    ("ddtheta_l", "ddtheta_l [rad/s^2]", ("tau_m", "J_m", "r_l", "r_m")),
    ("N", "N [pulses/turn]", ("link_resolution_deg", "r_l", "r_e")),
    ("N_e", "N_e [disc lines]", ("link_resolution_deg", "r_l", "r_e")),
    ("dtheta_m_turns", "dtheta_m [turns/s]", ("pulse_rate", "link_resolution_deg", "r_m", "r_e")),
    ("dtheta_m_rad", "dtheta_m [rad/s]", ("pulse_rate", "link_resolution_deg", "r_m", "r_e")),
)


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
    return {name: finite_number(a[label], name, keys, data) for name, label, keys in _FROM_MODEL}, a


def check(d: dict, a: dict, exact) -> list:
    """The answers verified from equal pitch-circle arcs, a scan over the reduction and the
    encoder's definition (independent of the package)."""
    from .parse import as_float, close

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


SPEC = Exercise(
    key="ex4",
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
        Answer("dtheta_m_turns", "the motor speed", "turns/s", r"\dot\theta_m"),
        Answer("dtheta_m_rad", "the motor speed", "rad/s", r"\dot\theta_m"),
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
    compute=compute,
    check=check,
    draw=draw,
    package_names={"radius 0": "r_m", "radius 1": "r_e", "radius 2": "r_l",
                   "encoder_per_link": "n_el"},
)
