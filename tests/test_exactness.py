"""One conversion at the entry: exact in -> exact out, float in -> float out, for every public function.

Each case is a public function with exact data (Python ints, sympy Integers,
Rationals and exact constants such as pi/3). Called with those data it must
return sympy objects without a single Float atom; called with the same data
as Python floats it must return floats (numpy float arrays or Python
floats) and nothing symbolic; and the two must agree.
"""

import math

import numpy as np
import pytest
import sympy as sp

from robotics1 import dh, rotations as rot, transforms as tf, transmission as tr, workspace as ws
from robotics1.models import gear_train, ppr_robot, rolling_cylinder, rppr_robot

R, pi = sp.Rational, sp.pi


def to_float(value):
    """The same data as Python floats (strings and containers kept)."""
    if isinstance(value, str):
        return value
    if isinstance(value, dict):
        return {k: to_float(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return type(value)(to_float(v) for v in value)
    if isinstance(value, sp.MatrixBase):
        return np.array(value.evalf(30).tolist(), dtype=float)
    return float(value)


def leaves(out):
    """The scalars of a result (matrices, arrays, tuples, lists, dicts of them)."""
    if isinstance(out, dict):
        return [x for v in out.values() for x in leaves(v)]
    if isinstance(out, (sp.MatrixBase, np.ndarray)):
        return list(np.asarray(out.tolist(), dtype=object).ravel()) if isinstance(out, sp.MatrixBase) \
            else list(out.ravel())
    if isinstance(out, (list, tuple)):
        return [x for v in out for x in leaves(v)]
    if isinstance(out, ws.WorkspaceBoundary):
        return [out.area]
    return [out]


def is_exact(x):
    return isinstance(x, (sp.Basic, int)) and not isinstance(x, bool) and not sp.sympify(x).atoms(sp.Float)


def is_float(x):
    return isinstance(x, (float, np.floating)) or (isinstance(x, (int, np.integer)) and not isinstance(x, bool))


PPR = ppr_robot.dh_chain(R(1, 2))
LINK = dh.DHLink(pi / 2, R(1, 2), 0, 0, "R")

# (label, function, exact arguments); the float arguments are to_float(exact arguments)
CASES = [
    ("rotations.rot_x", rot.rot_x, (pi / 3,)),
    ("rotations.rot_y", rot.rot_y, (pi / 3,)),
    ("rotations.rot_z", rot.rot_z, (-pi / 4,)),
    ("rotations.rot_axis", lambda a: rot.rot_axis("y", a), (pi / 6,)),
    ("rotations.skew", rot.skew, ((R(1, 2), 2, -3),)),
    ("rotations.rotation_from_euler", lambda a: rot.rotation_from_euler("ZXY", a), ((pi / 2, pi / 4, -pi / 4),)),
    ("rotations.rotation_from_euler fixed", lambda a: rot.rotation_from_euler("YXY", a, axes="fixed"),
     ((pi / 3, R(1, 1), -pi / 6),)),
    ("rotations.rotation_from_axis_angle", rot.rotation_from_axis_angle, ((0, -sp.sqrt(2) / 2, sp.sqrt(2) / 2), pi / 6)),
    ("transforms.transform_from", tf.transform_from, ([[0, 0, 1], [1, 0, 0], [0, 1, 0]], (R(1, 4), 0, R(1, 10)))),
    ("transforms.translation", tf.translation, (R(1, 2), 2, R(-3, 4))),
    ("transforms.rotation_transform", lambda a: tf.rotation_transform("x", a), (pi / 3,)),
    ("transforms.invert_transform", lambda a, p: tf.invert_transform(tf.transform_from(rot.rot_z(a), p)),
     (pi / 3, (1, R(1, 2), 0))),
    ("transforms.check_transform", lambda a: tf.check_transform(tf.rotation_transform("z", a)), (pi / 6,)),
    ("transforms.position_of", lambda p: tf.position_of(tf.translation(*p)), ((R(1, 2), 1, 2),)),
    ("transforms.rotation_of", lambda a: tf.rotation_of(tf.rotation_transform("y", a)), (pi / 4,)),
    ("dh.dh_matrix", dh.dh_matrix, (pi / 2, R(1, 2), 1, pi / 3)),
    ("dh.DHLink.transform", LINK.transform, (pi / 6,)),
    ("dh.DHChain.fk", PPR.fk, ((R(1, 2), 1, -pi / 4),)),
    ("dh.DHChain.transforms", PPR.transforms, ((R(1, 2), 1, -pi / 4),)),
    ("workspace.rectangle_arc_workspace", ws.rectangle_arc_workspace, ((0, 4), (0, 3), 1, (-pi / 4, pi / 2))),
    ("workspace.Arc.green", lambda c, r, a, b: ws.Arc(c, r, a, b).green(), ((R(1, 2), 1), 2, 0, pi / 3)),
    ("transmission.GearTrain.reduction", lambda *r: tr.GearTrain(r).reduction(0, 1), (R(1, 2), 40, 10)),
    ("transmission.GearTrain.ratio", lambda *r: tr.GearTrain(r).ratio(0, 2), (R(1, 2), 40, 10)),
    ("transmission.GearTrain.angle", lambda v, *r: tr.GearTrain(r).angle(0, 1, v), (R(1, 1440), R(1, 2), 40, 10)),
    ("transmission.link_acceleration", tr.link_acceleration, (10, R(71, 100000), R(71, 250), 20)),
    ("transmission.optimal_reduction", tr.optimal_reduction, (R(71, 100000), R(71, 250))),
    ("transmission.matched_link_inertia", tr.matched_link_inertia, (R(71, 100000), 20)),
    ("transmission.speed_from_pulse_rate", tr.speed_from_pulse_rate, (sp.Integer(100), 144000)),
    ("rolling_cylinder.initial_pose", rolling_cylinder.initial_pose, (R(1, 2), R(1, 10))),
    ("rolling_cylinder.rolling", rolling_cylinder.rolling, (R(3, 2), R(1, 10))),
    ("rolling_cylinder.cylinder_pose", rolling_cylinder.cylinder_pose, (R(1, 2), R(1, 10), R(3, 2), pi / 3, -pi / 2)),
    ("ppr_robot.dh_chain", lambda L, q: ppr_robot.dh_chain(L).fk(q), (R(1, 2), (1, 2, -pi / 2))),
    ("ppr_robot.to_workspace", ppr_robot.to_workspace, ((1, R(1, 2), -pi / 4),)),
    ("ppr_robot.from_workspace", ppr_robot.from_workspace, ((1, R(1, 2), pi / 4),)),
    ("ppr_robot.phi_range", ppr_robot.phi_range, ((-3 * pi / 4, 0),)),
    ("ppr_robot.workspace", ppr_robot.workspace, (R(1, 2), (R(1, 2), 2), (R(1, 2), R(5, 2)), (-3 * pi / 4, 0))),
    ("gear_train.answers", gear_train.answers, (R(1, 2), 40, 10, R(71, 100000), 10, R(1, 100), 100)),
    ("rppr_robot.task_vector", rppr_robot.task_vector, ((pi / 4, R(6, 5), 1, pi / 2), R(3, 2))),
    ("rppr_robot.branch", rppr_robot.branch, ((2, 2, 4, -pi / 4), R(3, 2), -1)),
    ("rppr_robot.fixed_joints", rppr_robot.fixed_joints, (4, -pi / 4, R(3, 2))),
    ("rppr_robot.q1_atan2_arguments", rppr_robot.q1_atan2_arguments, (2, 2, R(3, 2), 1)),
    ("rppr_robot.jacobian", rppr_robot.jacobian, ((pi / 4, R(6, 5), 1, pi / 3), R(3, 2))),
    ("rppr_robot.jacobian_determinant", rppr_robot.jacobian_determinant, ((pi / 4, R(6, 5), -1, pi / 3), R(3, 2))),
    ("rppr_robot.ws1_radius", rppr_robot.ws1_radius, (pi / 3, R(3, 2))),
]


@pytest.mark.parametrize("label, fn, args", CASES, ids=[c[0] for c in CASES])
def test_exact_in_exact_out(label, fn, args):
    out = leaves(fn(*args))
    assert out and all(is_exact(x) for x in out), f"{label}: {[x for x in out if not is_exact(x)]}"


@pytest.mark.parametrize("label, fn, args", CASES, ids=[c[0] for c in CASES])
def test_float_in_float_out_and_the_same_numbers(label, fn, args):
    float_args = tuple(a if isinstance(a, int) and label.endswith("branch") and a in (1, -1) else to_float(a)
                       for a in args)
    out = leaves(fn(*float_args))
    assert out and all(is_float(x) for x in out), f"{label}: {[x for x in out if not is_float(x)]}"
    exact = [float(sp.N(x, 30)) for x in leaves(fn(*args))]
    np.testing.assert_allclose(np.array(out, dtype=float), exact, rtol=1e-12, atol=1e-12)


def test_the_issue_examples_are_exact():
    assert tr.GearTrain([R(1, 2), 40, 10]).reduction(0, 1) == 80
    assert isinstance(tr.GearTrain([R(1, 2), 40, 10]).reduction(0, 1), sp.Integer)
    assert tr.matched_link_inertia(R(71, 100000), 20) == R(71, 250)
    assert gear_train.answers(R(1, 2), 40, 10, R(71, 100000), 10, R(1, 100), 100)["dtheta_m [rad/s]"] == -pi / 9
    assert gear_train.answers(R(1, 2), 40, 10, R(71, 100000), 10, R(1, 100), 100)["dtheta_m [turns/s]"] == R(-1, 18)
    assert tr.encoder_pulses_per_turn(R(1, 100), R(1, 4)) == 144000


def test_inverse_maps_take_exact_data_and_solve_in_floats():
    """The inverse maps solve numbers: exact data are evaluated once at the entry."""
    sol = rot.euler_from_rotation(rot.rotation_from_euler("ZXY", (pi / 2, pi / 4, -pi / 4)), "ZXY")
    assert all(isinstance(v, float) for s in sol.solutions for v in s)
    np.testing.assert_allclose(sol.solutions[0], (math.pi / 2, math.pi / 4, -math.pi / 4), atol=1e-15)
    aa = rot.axis_angle_from_rotation(rot.rot_x(pi / 3))
    assert aa.theta == pytest.approx(math.pi / 3, abs=1e-15)
    res = rppr_robot.inverse_kinematics((2, 2, 4, -pi / 4), R(3, 2))
    assert res.kind == "regular" and all(isinstance(v, float) for s in res.solutions for v in s)


def test_case_list_covers_every_public_formula():
    """A new public function of a numeric module needs its exactness case here."""
    covered = {c[0].split(" ")[0] for c in CASES}
    numeric_only = {"rotations.euler_from_rotation", "rotations.axis_angle_from_rotation", "rotations.check_rotation",
                    "rotations.scipy_sequence", "rppr_robot.inverse_kinematics", "rppr_robot.in_ws1",
                    "rppr_robot.in_secondary_workspace", "rppr_robot.reachable_alpha", "rppr_robot.dh_chain",
                    "transmission.encoder_pulses_per_turn", "transmission.disc_lines", "dh.joint_symbols",
                    "workspace.sample_reachable", "ppr_robot.joint_ranges", "gear_train.gear_train",
                    "transmission.GearTrain", "dh.DHLink", "dh.DHChain", "workspace.Segment", "workspace.Arc",
                    "workspace.WorkspaceBoundary", "rotations.EulerSolution", "rotations.AxisAngleSolution",
                    "rppr_robot.RPPRInverse", "rppr_robot.classify"}
    modules = {"rotations": rot, "transforms": tf, "dh": dh, "workspace": ws, "transmission": tr,
               "rolling_cylinder": rolling_cylinder, "ppr_robot": ppr_robot, "gear_train": gear_train,
               "rppr_robot": rppr_robot}
    missing = []
    for short, module in modules.items():
        for name in module.__all__:
            if not callable(getattr(module, name)):
                continue
            label = f"{short}.{name}"
            if label not in numeric_only and not any(c.startswith(label) for c in covered):
                missing.append(label)
    assert not missing, missing
