"""The one text form of every inverse result, word for word (the chapters print these lines)."""

import numpy as np
import pytest

from robotics1.models import rppr_robot as rppr
from robotics1.rotations import axis_angle_from_rotation, euler_from_rotation, rot_x, rot_z, rotation_from_euler

R_IF = rotation_from_euler("YXY", (0.3791, -1.3668, -0.4769), axes="fixed")

CASES = [
    (lambda: euler_from_rotation(R_IF, "YXY", "fixed"),
     "YXY (fixed axes): regular, sigma = 0.9793, two solutions (-2.7625, 1.3668, 2.6647)  and  "
     "(0.3791, -1.3668, -0.4769) rad  [sigma = 0.9793 > tol = 1e-10: two solutions]"),
    (lambda: euler_from_rotation(rot_z(0.7), "ZXZ"),
     "ZXZ (moving axes): singular (sigma = 0.0e+00 <= 1e-10), middle angle = 0.0000, only first + third = 0.7000 "
     "is fixed  [sigma = 0.0e+00 <= tol = 1e-10: the first and third rotations are about the same line, only "
     "first + third is fixed]"),
    (lambda: euler_from_rotation(rotation_from_euler("ZXZ", (0.5, np.pi, 0.2)), "ZXZ", tol=1e-8),
     "ZXZ (moving axes): singular (sigma = 1.2e-16 <= 1e-08), middle angle = 3.1416, only first - third = 0.3000 "
     "is fixed  [sigma = 1.2e-16 <= tol = 1e-08: the first and third rotations are about the same line, only "
     "first - third is fixed]"),
    (lambda: axis_angle_from_rotation(np.eye(3)),
     "singular: theta = 0 (R = I), the axis is undefined  [|sin theta| = 0.0e+00 <= tol = 1e-10 and cos theta > 0: "
     "R = I]"),
    (lambda: axis_angle_from_rotation(rot_z(np.pi)),
     "singular: theta = pi, the two opposite axes +-(0.0000, 0.0000, 1.0000)  [|sin theta| = 1.2e-16 <= tol = 1e-10 "
     "and cos theta < 0: theta = pi]"),
    (lambda: axis_angle_from_rotation(rot_x(0.5)),
     "regular: theta = 0.5000 rad about r = (1.0000, 0.0000, 0.0000) (or -theta about -r)  [|sin theta| = 0.4794 > "
     "tol = 1e-10]"),
    (lambda: rppr.inverse_kinematics([2, 2, 4, -np.pi / 4], 1.5),
     "regular: q+ = (1.9718, 5.0607, 2.6220, -0.7854), q- = (-0.4010, 5.0607, -2.6220, -0.7854)  "
     "[sqrt(px^2 + py^2) = 2.828 > L|cos(alpha)| = 1.061: two solutions, q3 = +-2.622]"),
    (lambda: rppr.inverse_kinematics([0, 0, 3, np.pi / 2], 1.5),
     "singular-infinite: q1 free, q2 = 1.5000, q3 = 0.0000, q4 = 1.5708  [q3 = 0 and the target is on z0: "
     "sqrt(px^2 + py^2) + L|cos(alpha)| = 9.2e-17 <= tol = 1e-09, so q1 is undefined, any value solves]"),
    (lambda: rppr.inverse_kinematics([1, 1, 2, 0], 1.5),
     "none: no solution  [out of the workspace WS1(alpha): sqrt(px^2 + py^2) = 1.414 < L|cos(alpha)| = 1.5, "
     "q3^2 = px^2 + py^2 - L^2 cos^2(alpha) = -0.25 < 0]"),
    (lambda: rppr.inverse_kinematics([0, 1.5, 4, 0], 1.5),
     "singular-single: q = (1.5708, 4.0000, 0.0000, 0.0000)  [q3 = 0: the target is on the cylinder "
     "px^2 + py^2 = L^2 cos^2(alpha) of radius 1.5 (margin 0)]"),
]


@pytest.mark.parametrize("make, text", CASES, ids=range(len(CASES)))
def test_text_form(make, text):
    sol = make()
    assert str(sol) == text
    assert str(sol) == f"{sol.describe()}  [{sol.reason}]"


def test_describe_takes_the_decimals():
    assert euler_from_rotation(R_IF, "YXY", "fixed").describe(2) == (
        "YXY (fixed axes): regular, sigma = 0.98, two solutions (-2.76, 1.37, 2.66)  and  (0.38, -1.37, -0.48) rad")
    assert euler_from_rotation(rot_z(0.7), "ZXZ").describe(1) == (
        "ZXZ (moving axes): singular (sigma = 0.0e+00 <= 1e-10), middle angle = 0.0, only first + third = 0.7 is fixed")
    assert axis_angle_from_rotation(rot_x(0.5)).describe(1) == (
        "regular: theta = 0.5 rad about r = (1.0, 0.0, 0.0) (or -theta about -r)")
    assert axis_angle_from_rotation(rot_z(np.pi)).describe(1) == "singular: theta = pi, the two opposite axes +-(0.0, 0.0, 1.0)"
    assert rppr.inverse_kinematics([2, 2, 4, -np.pi / 4], 1.5).describe(1) == (
        "regular: q+ = (2.0, 5.1, 2.6, -0.8), q- = (-0.4, 5.1, -2.6, -0.8)")
    assert rppr.inverse_kinematics([0, 1.5, 4, 0], 1.5).describe(2) == "singular-single: q = (1.57, 4.00, 0.00, 0.00)"
    assert rppr.inverse_kinematics([0, 0, 3, np.pi / 2], 1.5).describe(1) == (
        "singular-infinite: q1 free, q2 = 1.5, q3 = 0.0, q4 = 1.6")
