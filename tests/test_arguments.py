"""Every argument of every public function is checked, and its error names it.

For each public function and each of its data arguments, a bad value
(NaN, a negative size, a string) must raise ``ValueError`` whose message
starts with ``Expected <that argument's name>``: one message style, and the
reader is told which argument is wrong.
"""

import math
import re

import numpy as np
import pytest
import sympy as sp

from robotics1 import dh, rotations as rot, transforms as tf, transmission as tr, workspace as ws
from robotics1.checks import assert_printed
from robotics1.models import gear_train, ppr_robot, rolling_cylinder, rppr_robot
from robotics1.printing import matrix_text

NAN = float("nan")
BOX = ws.rectangle_arc_workspace((0, 4), (0, 3), 1.0, (0.0, math.pi / 2))
TRAIN = tr.GearTrain([0.5, 40.0, 10.0])

# (label, function, valid keyword arguments, {argument: (bad value, name in the message)})
#: good data of the gear train (the exam's, as floats)
GEARS = dict(r_m=0.5, r_e=40.0, r_l=10.0, J_m=7.1e-4, tau_m=10.0, link_resolution_deg=0.01, pulse_rate=100.0)

CASES = [
    ("link_acceleration", tr.link_acceleration, dict(tau_m=10, J_m=1e-3, J_l=0.3, n=20),
     {"tau_m": (NAN, "tau_m"), "J_m": (0.0, "J_m"), "J_l": (-1.0, "J_l"), "n": (-2.0, "n")}),
    ("optimal_reduction", tr.optimal_reduction, dict(J_m=1e-3, J_l=0.3),
     {"J_m": (-1.0, "J_m"), "J_l": (0.0, "J_l")}),
    ("optimal_reduction nan", tr.optimal_reduction, dict(J_m=1e-3, J_l=0.3),
     {"J_m": (NAN, "J_m"), "J_l": (NAN, "J_l")}),
    ("matched_link_inertia nan", tr.matched_link_inertia, dict(J_m=1e-3, n=20), {"n": (NAN, "n")}),
    ("link_acceleration nan", tr.link_acceleration, dict(tau_m=10, J_m=1e-3, J_l=0.3, n=20),
     {"J_m": (NAN, "J_m"), "J_l": (NAN, "J_l"), "n": (NAN, "n")}),
    ("matched_link_inertia", tr.matched_link_inertia, dict(J_m=1e-3, n=20),
     {"J_m": (NAN, "J_m"), "n": (0.0, "n")}),
    ("matched_link_inertia positive", tr.matched_link_inertia, dict(J_m=1e-3, n=20),
     {"J_m": (-1.0, "J_m"), "n": (-3, "n")}),
    ("encoder_pulses_per_turn", tr.encoder_pulses_per_turn, dict(link_resolution_deg=0.01, encoder_per_link=0.25),
     {"link_resolution_deg": (NAN, "link_resolution_deg"), "encoder_per_link": (NAN, "encoder_per_link"),
      "rel_tol": (-1.0, "rel_tol")}),
    ("encoder_pulses_per_turn positive", tr.encoder_pulses_per_turn,
     dict(link_resolution_deg=0.01, encoder_per_link=0.25),
     {"link_resolution_deg": (-0.01, "link_resolution_deg"), "encoder_per_link": (0.0, "encoder_per_link")}),
    ("speed_from_pulse_rate", tr.speed_from_pulse_rate, dict(pulse_rate=100, pulses_per_turn=144000),
     {"pulse_rate": (NAN, "pulse_rate"), "pulses_per_turn": (NAN, "pulses_per_turn")}),
    ("speed_from_pulse_rate positive", tr.speed_from_pulse_rate, dict(pulse_rate=100, pulses_per_turn=144000),
     {"pulses_per_turn": (-5, "pulses_per_turn")}),
    ("disc_lines", tr.disc_lines, dict(pulses_per_turn=144000),
     {"pulses_per_turn": (0, "pulses_per_turn"), "quadrature": (3, "quadrature")}),
    ("GearTrain.angle", TRAIN.angle, dict(of=0, given=2, value=1.0), {"value": (NAN, "value")}),
    ("rot_x", rot.rot_x, dict(angle=0.1), {"angle": (NAN, "angle")}),
    ("rot_y", rot.rot_y, dict(angle=0.1), {"angle": (NAN, "angle")}),
    ("rot_z", rot.rot_z, dict(angle=0.1), {"angle": ("a", "angle")}),
    ("rot_axis", rot.rot_axis, dict(axis="x", angle=0.1), {"axis": ("w", "axis")}),
    ("skew", rot.skew, dict(v=(1, 2, 3)), {"v": ((1, NAN, 3), "v")}),
    ("rotation_from_euler", rot.rotation_from_euler, dict(sequence="ZXZ", angles=(0.1, 0.2, 0.3)),
     {"angles": ((0.1, NAN, 0.3), "angles"), "sequence": ("ZZX", "sequence"), "axes": ("up", "axes")}),
    ("rotation_from_axis_angle", rot.rotation_from_axis_angle, dict(r=(0.0, 0.0, 1.0), theta=0.3),
     {"r": ((0.0, NAN, 1.0), "r"), "theta": (NAN, "theta"), "unit_tol": (-1.0, "unit_tol")}),
    ("euler_from_rotation", rot.euler_from_rotation, dict(R=np.eye(3), sequence="XYZ"),
     {"R": (np.full((3, 3), NAN), "R"), "tol": (NAN, "tol"), "check_tol": (-1.0, "check_tol")}),
    ("axis_angle_from_rotation", rot.axis_angle_from_rotation, dict(R=np.eye(3)),
     {"R": (np.eye(2), "R"), "tol": (-1.0, "tol"), "check_tol": (NAN, "check_tol")}),
    ("check_rotation", rot.check_rotation, dict(R=np.eye(3)), {"R": ([[1, 0], [0, 1]], "R"), "tol": (NAN, "tol")}),
    ("transform_from", tf.transform_from, dict(R=np.eye(3), p=(0, 0, 0)),
     {"R": (np.eye(2), "R"), "p": ((0, 0), "p")}),
    ("translation", tf.translation, dict(x=1, y=2, z=3), {"x": (NAN, "x"), "y": ("b", "y"), "z": (NAN, "z")}),
    ("check_transform", tf.check_transform, dict(T=np.eye(4)), {"T": (np.eye(3), "T"), "tol": (-1.0, "tol")}),
    ("invert_transform", tf.invert_transform, dict(T=np.eye(4)), {"T": (np.eye(3), "T"), "tol": (NAN, "tol")}),
    ("dh_matrix", dh.dh_matrix, dict(alpha=0.0, a=1.0, d=0.0, theta=0.0),
     {"alpha": (NAN, "alpha"), "a": (NAN, "a"), "d": ("x", "d"), "theta": (NAN, "theta")}),
    ("DHLink", dh.DHLink, dict(alpha=0.0, a=1.0, d=0.0, theta=0.0),
     {"alpha": (NAN, "alpha"), "a": (NAN, "a"), "d": (NAN, "d"), "theta": (NAN, "theta"), "joint": ("S", "joint")}),
    ("DHChain", dh.DHChain, dict(links=[(0, 1.0, 0, 0, "R")]),
     {"tol": (NAN, "tol"), "base": (np.eye(3), "base"), "tool": (2 * np.eye(4), "tool")}),
    ("joint_symbols", dh.joint_symbols, dict(n=2), {"n": (0, "n")}),
    ("rectangle_arc_workspace", ws.rectangle_arc_workspace,
     dict(x_range=(0, 4), y_range=(0, 3), radius=1.0, angle_range=(0.0, 1.0)),
     {"radius": (-1.0, "radius"), "x_range": ((NAN, 4), "x_m"), "y_range": ((0, NAN), "y_M")}),
    ("rectangle_arc_workspace angles", ws.rectangle_arc_workspace,
     dict(x_range=(0, 4), y_range=(0, 3), radius=1.0, angle_range=(0.0, 1.0)),
     {"angle_range": ((NAN, 1.0), "phi_m"), "x_range": ((0, "a"), "x_M"), "y_range": (("a", 3), "y_m")}),
    ("rectangle_arc_workspace high", ws.rectangle_arc_workspace,
     dict(x_range=(0, 4), y_range=(0, 3), radius=1.0, angle_range=(0.0, 1.0)),
     {"angle_range": ((0.0, NAN), "phi_M"), "x_range": ((4, 0), "x_range"), "y_range": ((3, 0), "y_range")}),
    ("WorkspaceBoundary.contains", BOX.contains, dict(points=[1.0, 1.0]), {"tol": (-1.0, "tol")}),
    ("WorkspaceBoundary.preimage", BOX.preimage, dict(points=[1.0, 1.0]), {"tol": (NAN, "tol")}),
    ("WorkspaceBoundary.resample", BOX.resample, dict(n=4), {"n": (0, "n")}),
    ("sample_reachable", ws.sample_reachable, dict(position=lambda q: q, ranges=[(0, 1), (0, 1)], n=3),
     {"n": (0, "n"), "ranges": ([(0, 1), (1, 0)], "range 2")}),
    ("initial_pose", rolling_cylinder.initial_pose, dict(h=0.5, r=0.1), {"h": (0.0, "h"), "r": (-0.1, "r")}),
    ("rolling", rolling_cylinder.rolling, dict(d=1.0, r=0.1), {"d": (NAN, "d"), "r": (0.0, "r")}),
    ("cylinder_pose", rolling_cylinder.cylinder_pose, dict(h=0.5, r=0.1, d=1.5, vartheta=0.1, varphi=0.2),
     {"h": (NAN, "h"), "r": (NAN, "r"), "d": (NAN, "d"), "vartheta": (NAN, "vartheta"), "varphi": (NAN, "varphi")}),
    ("ppr dh_chain", ppr_robot.dh_chain, dict(L=0.5), {"L": (0.0, "L")}),
    ("ppr to_workspace", ppr_robot.to_workspace, dict(q=(1, 2, 3)), {"q": ((1, 2), "q")}),
    ("ppr from_workspace", ppr_robot.from_workspace, dict(w=(1, 2, 3)), {"w": ((1, NAN, 3), "w")}),
    ("ppr phi_range", ppr_robot.phi_range, dict(q3_range=(-1, 0)), {"q3_range": ((0, -1), "q3_range")}),
    ("ppr joint_ranges", ppr_robot.joint_ranges, dict(q1_range=(0, 1), q2_range=(0, 1), q3_range=(-1, 0)),
     {"q1_range": ((1, 0), "q1_range"), "q2_range": ((1, 0), "q2_range"), "q3_range": ((1, 0), "q3_range")}),
    ("ppr workspace", ppr_robot.workspace, dict(L=0.5, q1_range=(0.5, 2.0), q2_range=(0.5, 2.5), q3_range=(-1, 0)),
     {"L": (-0.5, "radius"), "q1_range": ((2, 1), "q1_range"), "q2_range": ((2, 1), "q2_range")}),
    ("gear_train answers", gear_train.answers, GEARS,
     {"r_m": (NAN, "r_m"), "r_e": (NAN, "r_e"), "r_l": (NAN, "r_l"), "J_m": (NAN, "J_m"), "tau_m": (NAN, "tau_m"),
      "link_resolution_deg": (NAN, "link_resolution_deg"), "pulse_rate": (NAN, "pulse_rate")}),
    ("gear_train positive", gear_train.answers, GEARS,
     {"r_m": (-1, "radius 0"), "r_e": (-1, "radius 1"), "r_l": (0, "radius 2"), "J_m": (-1, "J_m")}),
    ("rppr task_vector", rppr_robot.task_vector, dict(q=(0, 1, 1, 0), L=1.5), {"q": ((0, 1), "q"), "L": (0, "L")}),
    ("rppr jacobian", rppr_robot.jacobian, dict(q=(0, 1, 1, 0), L=1.5), {"q": ((0, NAN, 1, 0), "q"), "L": (-1, "L")}),
    ("rppr jacobian_determinant", rppr_robot.jacobian_determinant, dict(q=(0, 1, 1, 0), L=1.5),
     {"q": ((0, 1, 1), "q"), "L": (NAN, "L")}),
    ("rppr branch", rppr_robot.branch, dict(r_d=(2, 2, 4, 0), L=1.5),
     {"r_d": ((2, 2, 4), "r_d"), "L": (0, "L"), "sign": (0, "sign")}),
    ("rppr inverse_kinematics", rppr_robot.inverse_kinematics, dict(r_d=(2, 2, 4, 0), L=1.5),
     {"r_d": ((2, NAN, 4, 0), "r_d"), "L": (-1.5, "L"), "tol": (NAN, "tol")}),
    ("rppr ws1_radius", rppr_robot.ws1_radius, dict(alpha=0.3, L=1.5), {"alpha": (NAN, "alpha"), "L": (0, "L")}),
    ("rppr in_ws1", rppr_robot.in_ws1, dict(p=(1, 1, 1), alpha=0.0, L=1.5),
     {"p": ((1, 1), "p"), "alpha": (NAN, "alpha"), "L": (0, "L"), "tol": (-1, "tol")}),
    ("rppr reachable_alpha", rppr_robot.reachable_alpha, dict(p=(1, 1, 1), L=1.5),
     {"p": ((1, NAN, 1), "p"), "L": (sp.Symbol("L"), "L")}),
    ("matrix_text", matrix_text, dict(M=np.eye(2)), {"M": ([[NAN]], "M"), "decimals": (-1, "decimals")}),
]
PARAMS = [(label, fn, good, arg, bad, name) for label, fn, good, bads in CASES for arg, (bad, name) in bads.items()]


@pytest.mark.parametrize("label, fn, good, arg, bad, name", PARAMS,
                         ids=[f"{p[0]}-{p[3]}" for p in PARAMS])
def test_a_bad_argument_is_named_in_the_error(label, fn, good, arg, bad, name):
    fn(**good)                                              # the valid call works
    with pytest.raises(ValueError, match=rf"^Expected {re.escape(name)}\b"):
        fn(**{**good, arg: bad})


def test_every_message_is_one_sentence_in_one_style():
    for label, fn, good, arg, bad, name in PARAMS:
        with pytest.raises(ValueError) as err:
            fn(**{**good, arg: bad})
        text = str(err.value)
        assert text.startswith("Expected ") and ", got " in text and text.endswith("."), (label, arg, text)


def test_quadrature_accepts_each_of_1_2_4_and_rounds_up():
    assert [tr.disc_lines(10, q) for q in (1, 2, 4)] == [10, 5, 3]
    for bad in (True, 0, 3, 8, 2.5):
        with pytest.raises(ValueError, match="Expected quadrature to be 1, 2 or 4"):
            tr.disc_lines(10, bad)


def test_assert_printed_names_the_value():
    with pytest.raises(AssertionError, match=r"^J_l: computed 0.3 does not match"):
        assert_printed(0.3, 0.284, decimals=3, name="J_l")


NAN_PARAMS = [(label, fn, good, arg, name) for label, fn, good, arg, bad, name in PARAMS
              if not (isinstance(bad, float) and math.isnan(bad))
              and arg not in ("ranges", "x_range", "y_range", "angle_range", "q1_range", "q2_range", "q3_range",
                              "points")]


@pytest.mark.parametrize("label, fn, good, arg, name", NAN_PARAMS, ids=[f"{p[0]}-{p[3]}" for p in NAN_PARAMS])
def test_nan_in_any_argument_is_named_too(label, fn, good, arg, name):
    """NaN reaches the one conversion (or the argument's own check) and is named there."""
    if name.startswith("radius "):
        name = arg                                           # answers() converts its data first
    with pytest.raises(ValueError, match=rf"^Expected {re.escape(name)}\b"):
        fn(**{**good, arg: NAN})
