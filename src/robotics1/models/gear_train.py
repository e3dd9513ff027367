"""The gear train of Exercise 4: motor gear, middle gear (with the
incremental encoder) and link gear, and every answer of the exercise.

Examples
--------
>>> import sympy as sp
>>> exact = answers(sp.Rational(1, 2), 40, 10, sp.Rational(71, 100000), 10, sp.Rational(1, 100), 100)
>>> exact["n"], exact["dtheta_m [rad/s]"]
(20, -pi/9)
>>> round(answers(0.5, 40.0, 10.0, 7.1e-4, 10.0, 0.01, 100.0)["J_l [kg m^2]"], 6)
0.284

The exam's data are in its specification (:mod:`robotics1.exam.ex4`) and data file.
"""

from __future__ import annotations

from .._backend import inputs
from .. import transmission as tr

__all__ = ["GEAR_NAMES", "gear_train", "answers"]

#: The gears, from the motor to the link.
GEAR_NAMES = ("motor gear", "middle gear", "link gear")



def gear_train(r_m, r_e, r_l) -> tr.GearTrain:
    """The three gears as a :class:`robotics1.transmission.GearTrain` named ``GEAR_NAMES``."""
    return tr.GearTrain([r_m, r_e, r_l], names=GEAR_NAMES)


def answers(r_m, r_e, r_l, J_m, tau_m, link_resolution_deg, pulse_rate) -> dict:
    """Every answer of the exercise, from the package's functions: the
    reductions, the matched link inertia, the link acceleration, the encoder
    counts and disc lines, and the motor speed from the encoder's count rate.
    Exact data give exact answers, floats give floats."""
    bk, data = inputs({"r_m": r_m, "r_e": r_e, "r_l": r_l, "J_m": J_m, "tau_m": tau_m,
                       "link_resolution_deg": link_resolution_deg, "pulse_rate": pulse_rate})
    r_m, r_e, r_l, J_m, tau_m, link_resolution_deg, pulse_rate = data
    train = gear_train(r_m, r_e, r_l)
    motor, middle, link = GEAR_NAMES
    n = train.reduction(motor, link)
    n_el = train.reduction(middle, link)
    J_l = tr.matched_link_inertia(J_m, n)
    N = tr.encoder_pulses_per_turn(link_resolution_deg, n_el)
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
