"""The gear train of Exercise 4: motor gear, middle gear (with the
incremental encoder) and link gear, and every answer of the exercise.

Examples
--------
>>> answers()["n"], answers()["dtheta_m [rad/s]"]
(20, -pi/9)
>>> round(answers(**{k: float(v) for k, v in EXAM.items()})["J_l [kg m^2]"], 6)
0.284
"""

from __future__ import annotations

import sympy as sp

from .._backend import inputs
from .. import transmission as tr

__all__ = ["GEAR_NAMES", "EXAM", "gear_train", "answers"]

#: The gears, from the motor to the link.
GEAR_NAMES = ("motor gear", "middle gear", "link gear")

#: The exam's data, exact: pitch radii [cm], motor inertia [kg m^2], motor
#: torque [N m], wanted link resolution [deg], encoder count rate [pulses/s].
EXAM = {"r_m": sp.Rational(1, 2), "r_e": sp.Integer(40), "r_l": sp.Integer(10),
        "J_m": sp.Rational(71, 100000), "tau_m": sp.Integer(10),
        "link_resolution": sp.Rational(1, 100), "pulse_rate": sp.Integer(100)}


def gear_train(r_m=EXAM["r_m"], r_e=EXAM["r_e"], r_l=EXAM["r_l"]) -> tr.GearTrain:
    """The three gears as a :class:`robotics1.transmission.GearTrain` named ``GEAR_NAMES``."""
    return tr.GearTrain([r_m, r_e, r_l], names=GEAR_NAMES)


def answers(r_m=EXAM["r_m"], r_e=EXAM["r_e"], r_l=EXAM["r_l"], J_m=EXAM["J_m"], tau_m=EXAM["tau_m"],
            link_resolution=EXAM["link_resolution"], pulse_rate=EXAM["pulse_rate"]) -> dict:
    """Every answer of the exercise, from the package's functions: the
    reductions, the matched link inertia, the link acceleration, the encoder
    counts and disc lines, and the motor speed from the encoder's count rate.
    Exact data give exact answers, floats give floats."""
    bk, data = inputs({"r_m": r_m, "r_e": r_e, "r_l": r_l, "J_m": J_m, "tau_m": tau_m,
                       "link_resolution": link_resolution, "pulse_rate": pulse_rate})
    r_m, r_e, r_l, J_m, tau_m, link_resolution, pulse_rate = data
    train = gear_train(r_m, r_e, r_l)
    motor, middle, link = GEAR_NAMES
    n = train.reduction(motor, link)
    n_el = train.reduction(middle, link)
    J_l = tr.matched_link_inertia(J_m, n)
    N = tr.encoder_pulses_per_turn(link_resolution, n_el)
    speed_e = tr.speed_from_pulse_rate(pulse_rate, N)
    dtheta_m = train.angle(motor, given=middle, value=speed_e)
    return {
        "n_me": train.reduction(motor, middle),
        "n_el": n_el,
        "n": n,
        "J_l [kg m^2]": J_l,
        "ddtheta_l [rad/s^2]": tr.link_acceleration(tau_m, J_m, J_l, n),
        "N [pulses/turn]": N,
        "N_e [disc lines]": tr.disc_lines(N),
        "dtheta_m [turns/s]": dtheta_m,
        "dtheta_m [rad/s]": 2 * bk.pi * dtheta_m,
    }
