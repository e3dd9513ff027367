"""Tests of robotics1.dh: standard DH link transforms and chains."""

import numpy as np
import pytest
import sympy as sp

from robotics1.dh import DHChain, DHLink, dh_matrix, joint_symbols
from robotics1.rotations import rot_x, rot_z

L = sp.Symbol("L", positive=True)
Q = joint_symbols(3)

# The exam's solution: Table 2, wT0 and 3Te.
TABLE2 = [(-sp.pi / 2, 0, 0, 0, "P"), (-sp.pi / 2, 0, 0, -sp.pi / 2, "P"), (0, L, 0, 0, "R")]
W_T_0 = sp.Matrix([[0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 0], [0, 0, 0, 1]])
T3_E = sp.Matrix([[0, 0, 1, 0], [0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 0, 1]])


def homogeneous(R=None, p=(0, 0, 0), symbolic=False):
    """An independent 4x4 builder for the tests (not robotics1.transforms)."""
    if symbolic:
        T = sp.eye(4)
        if R is not None:
            T[:3, :3] = sp.Matrix(R)
        T[:3, 3] = sp.Matrix(p)
        return T
    T = np.eye(4)
    if R is not None:
        T[:3, :3] = np.asarray(R, dtype=float)
    T[:3, 3] = p
    return T


def dh_product(alpha, a, d, theta, symbolic=False):
    """Rz(theta) Tz(d) Tx(a) Rx(alpha), as four separate factors."""
    return (homogeneous(rot_z(theta), symbolic=symbolic) @ homogeneous(p=(0, 0, d), symbolic=symbolic)
            @ homogeneous(p=(a, 0, 0), symbolic=symbolic) @ homogeneous(rot_x(alpha), symbolic=symbolic))


def test_dh_matrix_equals_product_numeric():
    rng = np.random.default_rng(5)
    for _ in range(200):
        alpha, theta = rng.uniform(-np.pi, np.pi, 2)
        a, d = rng.uniform(-2, 2, 2)
        np.testing.assert_allclose(dh_matrix(alpha, a, d, theta), dh_product(alpha, a, d, theta),
                                   rtol=0, atol=1e-12)


def test_dh_matrix_equals_product_symbolic():
    alpha, a, d, theta = sp.symbols("alpha a d theta", real=True)
    diff = sp.simplify(dh_matrix(alpha, a, d, theta) - dh_product(alpha, a, d, theta, symbolic=True))
    assert diff == sp.zeros(4, 4)


def test_symbolic_and_numeric_agree():
    a1, a2 = sp.symbols("a1 a2", positive=True)
    chain = DHChain([(sp.pi / 2, a1, 0, 0, "R"), (0, a2, 0, sp.pi / 6, "P"), (-sp.pi / 3, 0, 0.5, 0, "R")])
    q = joint_symbols(3)
    T_sym = chain.fk(q)
    assert isinstance(T_sym, sp.MatrixBase)
    rng = np.random.default_rng(1)
    for _ in range(20):
        vals = rng.uniform(-1.5, 1.5, 3)
        lengths = {a1: 0.7, a2: 1.3}
        T_num = chain.subs(lengths).fk(vals)
        assert isinstance(T_num, np.ndarray) and T_num.dtype == float
        T_eval = np.array(T_sym.subs(lengths).subs(dict(zip(q, vals))).evalf(), dtype=float)
        np.testing.assert_allclose(T_num, T_eval, atol=1e-12)


def test_joint_variable_adds_to_theta_or_d():
    rev = DHLink(0, 1, 0.2, 0.3, "R")
    pri = DHLink(0, 1, 0.2, 0.3, "P")
    np.testing.assert_allclose(rev.transform(0.5), dh_matrix(0, 1, 0.2, 0.8), atol=1e-15)
    np.testing.assert_allclose(pri.transform(0.5), dh_matrix(0, 1, 0.7, 0.3), atol=1e-15)


def test_table2_chain_gives_the_exam_position_exactly():
    chain = DHChain(TABLE2, base=W_T_0, tool=T3_E)
    q1, q2, q3 = Q
    T = chain.fk(Q, simplify=True)
    expected = sp.Matrix([q2 - L * sp.sin(q3), q1 + L * sp.cos(q3), 0])
    assert sp.simplify(T[:3, 3] - expected) == sp.zeros(3, 1)
    # Homogeneous form as written in the solution.
    p_hom = chain.fk(Q) @ sp.Matrix([0, 0, 0, 1])
    assert sp.simplify(p_hom - sp.Matrix([*expected, 1])) == sp.zeros(4, 1)
    # The table itself, with the variables in their columns (Table 2).
    assert chain.table() == sp.Matrix([[-sp.pi / 2, 0, q1, 0], [-sp.pi / 2, 0, q2, -sp.pi / 2], [0, L, 0, q3]])


def test_table2_orientation_of_the_gripper():
    # z_e (approach) lies along the last link, y_e (jaws' slide) normal to it, in the plane.
    chain = DHChain(TABLE2, base=W_T_0, tool=T3_E)
    q3 = Q[2]
    R = chain.fk(Q, simplify=True)[:3, :3]
    link_dir = sp.Matrix([-sp.sin(q3), sp.cos(q3), 0])
    assert sp.simplify(R[:, 2] - link_dir) == sp.zeros(3, 1)
    assert sp.simplify(R[:, 1].dot(link_dir)) == 0 and R[2, 1] == 0
    assert sp.simplify(R.det() - 1) == 0


def test_transforms_lists_every_frame():
    chain = DHChain(TABLE2, base=W_T_0, tool=T3_E).subs({L: 0.5})
    poses = chain.transforms([1.0, 2.0, -0.4])
    assert len(poses) == chain.n + 2
    np.testing.assert_allclose(poses[0], np.array(W_T_0, dtype=float))
    np.testing.assert_allclose(poses[-1], poses[-2] @ np.array(T3_E, dtype=float), atol=1e-15)
    np.testing.assert_allclose(poses[-1], chain.fk([1.0, 2.0, -0.4]))
    origins = chain.origins([1.0, 2.0, -0.4])
    assert origins.shape == (5, 3)
    np.testing.assert_allclose(origins[-1], [2.0 - 0.5 * np.sin(-0.4), 1.0 + 0.5 * np.cos(-0.4), 0.0],
                               atol=1e-12)


def test_link_transform_is_A_i():
    chain = DHChain(TABLE2)
    q1, q2, q3 = Q
    # against the product of the four elementary factors (not dh_matrix, which link_transform calls)
    A3 = chain.link_transform(3, q3)
    assert sp.simplify(A3 - dh_product(0, L, 0, q3, symbolic=True)) == sp.zeros(4, 4)
    assert sp.simplify(A3 - dh_product(0, L, 0, q3 + 1, symbolic=True)) != sp.zeros(4, 4)
    A2 = chain.link_transform(2, 0.3)  # prismatic: the joint value is the offset d
    assert sp.simplify(A2 - dh_product(-sp.pi / 2, 0, sp.Float(0.3), -sp.pi / 2, symbolic=True)) == sp.zeros(4, 4)
    np.testing.assert_allclose(np.array(A2, dtype=float),
                               [[0, 0, 1, 0], [-1, 0, 0, 0], [0, -1, 0, 0.3], [0, 0, 0, 1]], atol=1e-15)
    with pytest.raises(ValueError, match="Expected a link index i in 1..3, got 0"):
        chain.link_transform(0, q1)


def test_exact_constants_with_numeric_q_give_numbers():
    chain = DHChain(TABLE2[:2])
    T = chain.fk([0.1, 0.2])
    assert isinstance(T, np.ndarray) and T.dtype == float


def test_properties_and_markdown():
    chain = DHChain(TABLE2)
    assert chain.n == 3
    assert chain.joints == ("prismatic", "prismatic", "revolute")
    assert "| 2 | $- \\frac{\\pi}{2}$ | $0$ | $q_{2}$ | $- \\frac{\\pi}{2}$ |" in chain.to_markdown()


def test_bad_input():
    with pytest.raises(ValueError, match="Expected joint to be 'revolute'/'R' or 'prismatic'/'P', got 'X'"):
        DHLink(0, 0, 0, 0, "X")
    chain = DHChain(TABLE2)
    with pytest.raises(ValueError, match="Expected q to hold 3 real numbers"):
        chain.fk([0.0, 1.0])
    with pytest.raises(ValueError, match="Expected q to hold 3 real numbers"):
        chain.fk(1.0)
    with pytest.raises(ValueError, match="Expected base to be a finite 4x4"):
        DHChain(TABLE2, base=np.eye(3))
    with pytest.raises(ValueError, match="Expected at least one DH link"):
        DHChain([])
    with pytest.raises(ValueError, match="Expected link 1 to be a DHLink"):
        DHChain([(0, 1, 0)])
    with pytest.raises(ValueError, match=r"Expected q\[1\] to be a finite real number"):
        chain.fk([0.0, float("nan"), 0.0])
    with pytest.raises(ValueError, match="substitute the symbols first"):
        DHLink(0, L, 0, 0, "R").transform(0.1, symbolic=False)


# --------------------------------------------------- drawing (robotics1.plotting.robots)
def test_robot_artists_follow_the_chain():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from robotics1.plotting.frames import make_3d_axes
    from robotics1.plotting.robots import RobotArtist2D, RobotArtist3D

    chain = DHChain(TABLE2, base=W_T_0, tool=T3_E).subs({L: 0.5})
    q = [1.0, 1.2, -0.5]
    fig, ax = plt.subplots()
    art = RobotArtist2D(ax, chain, [0.0, 0.0, 0.0], gripper=(0.1, 0.1), world=True)
    art.set_data(q)
    x, y = art.link_line.get_data()
    np.testing.assert_allclose(np.column_stack([x, y]), chain.origins(q)[:, :2], atol=1e-12)
    assert art.out_of_plane() == {"0": "x", "1": "x", "2": "z", "3": "z", "e": "x"}
    # the same frames seen from below the sheet: the out-of-plane axes point into it
    fig2, ax2 = plt.subplots()
    flipped = DHChain(TABLE2, base=np.diag([1.0, -1.0, -1.0, 1.0]) @ np.array(W_T_0, dtype=float)).subs({L: 0.5})
    assert all(v.startswith("-") for v in RobotArtist2D(ax2, flipped, q).out_of_plane().values())
    ax3 = make_3d_axes()
    art3 = RobotArtist3D(ax3, chain, q, gripper=(0.1, 0.1))
    assert list(art3.frames) == ["0", "1", "2", "3", "e"]
    for frame, T in zip(art3.frames.values(), chain.transforms(q)):
        np.testing.assert_allclose(frame.T, T, atol=1e-12)
    with pytest.raises(ValueError, match="substitute them first"):
        RobotArtist2D(ax, DHChain(TABLE2), q)
    with pytest.raises(ValueError, match="Expected plane to be one of"):
        RobotArtist2D(ax, chain, q, plane="xw")
    with pytest.raises(ValueError, match="Expected frame labels among"):
        RobotArtist2D(ax, chain, q, frames=["7"])
    plt.close("all")


# ------------------------------------------ base/tool and origins() validation (review findings)
@pytest.mark.parametrize("T, match", [
    (np.diag([2.0, 1.0, 1.0, 1.0]), "Expected base to be a rigid homogeneous transform.*orthonormal"),
    (np.diag([1.0, 1.0, -1.0, 1.0]), "Expected base to be a rigid homogeneous transform.*reflection"),
    (sp.diag(2, 1, 1, 1), "Expected base to be a rigid homogeneous transform.*orthonormal"),
    (sp.Matrix([[2, 0, 0, L], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]),
     "Expected base to be a rigid homogeneous transform.*orthonormal"),
    (sp.Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, L, 1]]),
     "Expected base to be a rigid homogeneous transform with last row \\(0, 0, 0, 1\\), got \\(0, 0, L, 1\\)"),
    ([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]], "Expected base to be a rigid.*last row"),
])
def test_base_must_be_rigid(T, match):
    with pytest.raises(ValueError, match=match):
        DHChain(TABLE2, base=T)
    with pytest.raises(ValueError, match=match.replace("base", "tool")):
        DHChain(TABLE2, tool=T)


def test_rigid_base_and_tool_still_accepted():
    a = sp.Symbol("a", real=True)
    c, s = np.cos(0.3), np.sin(0.3)
    for T in (W_T_0, T3_E, np.array(W_T_0, dtype=float) + 1e-12,           # float rounding
              [[c, -s, 0, 1], [s, c, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]],
              sp.Matrix([[sp.sqrt(2) / 2, -sp.sqrt(2) / 2, 0, L], [sp.sqrt(2) / 2, sp.sqrt(2) / 2, 0, 0],
                         [0, 0, 1, 0], [0, 0, 0, 1]]),                          # exact, symbolic translation
              sp.Matrix([[sp.cos(a), -sp.sin(a), 0, 0], [sp.sin(a), sp.cos(a), 0, 0],
                         [0, 0, 1, 0], [0, 0, 0, 1]])):                         # symbolic rotation: not simplified
        DHChain(TABLE2, base=T, tool=T)
    # the symbolic rotation block is checked once its symbol has a value
    scaled = sp.Matrix([[a, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    chain = DHChain(TABLE2, base=scaled)
    with pytest.raises(ValueError, match="Expected base to be a rigid homogeneous transform"):
        chain.subs({a: 2})
    chain.subs({a: 1})
    # a looser tolerance is a named argument, passed on by subs
    loose = DHChain(TABLE2, base=np.diag([1.0 + 1e-6, 1.0, 1.0, 1.0]), tol=1e-5)
    assert loose.subs({L: 1}).tol == 1e-5
    with pytest.raises(ValueError, match="Expected tol to be a finite real number >= 0, got -1"):
        DHChain(TABLE2, tol=-1.0)


def test_origins_with_free_symbols_says_which():
    with pytest.raises(ValueError, match="Expected numeric joint values and a numeric table for origins\\(\\), "
                                         "got free symbols L; substitute them first"):
        DHChain(TABLE2, base=W_T_0).origins([0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="got free symbols L, q1, q2"):
        DHChain(TABLE2).origins([Q[0], Q[1], 0.0])
    num = DHChain(TABLE2, base=W_T_0).subs({L: 0.5})
    with pytest.raises(ValueError, match="got free symbols q3;"):
        num.origins([0.0, 0.0, Q[2]])
    # exact numbers without symbols are fine
    np.testing.assert_allclose(num.origins([0, 0, sp.pi / 2]), num.origins([0.0, 0.0, np.pi / 2]), atol=1e-15)


# ------------------------------------------------------- mutation-test kills
def _translation_L(symbolic_entry=L):
    T = sp.eye(4)
    T[0, 3] = symbolic_entry
    return T


ONE_R = [(0, 1, 0, 0, "R")]


def test_joint_symbols_of_one_joint():
    assert joint_symbols(1) == (sp.Symbol("q1", real=True),)
    assert DHChain(ONE_R).table() == sp.Matrix([[0, 1, 0, sp.Symbol("q1", real=True)]])


@pytest.mark.parametrize("bad", [sp.nan, sp.zoo, sp.oo, -sp.oo])
def test_base_with_an_infinite_entry_is_refused_as_not_finite(bad):
    with pytest.raises(ValueError, match=r"^Expected base to be a finite 4x4 homogeneous transform, got \[\[1, 0, 0, "
                                         + f"{bad}".replace("+", r"\+").replace("-", r"\-") + r"\], "):
        DHChain(ONE_R, base=_translation_L(bad))


def test_base_and_tool_shape_and_type_messages():
    with pytest.raises(ValueError, match=r"^Expected base to be a 4x4 homogeneous transform, got shape \(3, 3\)\.$"):
        DHChain(ONE_R, base=sp.eye(3))
    with pytest.raises(ValueError, match=r"^Expected tool to be a 4x4 homogeneous transform, got 'abc'\.$"):
        DHChain(ONE_R, tool="abc")
    with pytest.raises(ValueError, match=r"^Expected base to be a real 4x4 homogeneous transform, "
                                         r"got \[\[1, 0, 0, I\], \[0, 1, 0, 0\], "):
        DHChain(ONE_R, base=_translation_L(sp.I))
    with pytest.raises(ValueError, match=r"^Expected at least one DH link, got an empty table\.$"):
        DHChain([])


def test_base_as_nested_lists_with_a_symbol_stays_symbolic():
    chain = DHChain(ONE_R, base=_translation_L().tolist())
    assert isinstance(chain.base, sp.MatrixBase) and chain.has_free_symbols
    assert chain.fk([0])[0, 3] == L + 1


def test_numeric_base_is_a_float_array_and_becomes_sympy_for_symbols():
    base = np.eye(4, dtype=int)
    base[1, 3] = 2
    chain = DHChain(ONE_R, base=base, tool=base.tolist())
    assert chain.base.dtype == float and chain.tool.dtype == float
    q1, = joint_symbols(1)
    poses = chain.transforms([q1])
    assert all(isinstance(T, sp.MatrixBase) for T in poses)
    # wTe = Ty(2) Rz(q1) Tx(1) Ty(2), by hand
    expected = sp.Matrix([[sp.cos(q1), -sp.sin(q1), 0, sp.cos(q1) - 2 * sp.sin(q1)],
                          [sp.sin(q1), sp.cos(q1), 0, 2 + sp.sin(q1) + 2 * sp.cos(q1)],
                          [0, 0, 1, 0], [0, 0, 0, 1]])
    assert sp.simplify(poses[-1] - expected) == sp.zeros(4, 4)
    np.testing.assert_allclose(chain.fk([0.0]), np.array(expected.subs(q1, 0), dtype=float), atol=1e-15)


def test_chain_is_symbolic_when_only_the_base_or_only_the_tool_has_a_symbol():
    for kwargs in ({"base": _translation_L()}, {"tool": _translation_L()}):
        chain = DHChain(ONE_R, **kwargs)
        assert chain.has_free_symbols
        assert sp.simplify(chain.fk([0.0])[0, 3] - (L + 1)) == 0
        with pytest.raises(ValueError, match=r"^Expected numeric joint values and a numeric table for origins\(\), "
                                             r"got free symbols L; substitute them first \(DHChain\.subs\)\.$"):
            chain.origins([0.0])


def test_symbolic_last_row_checks():
    """With free symbols: the last row exactly (0, 0, 0, 1), so tol = 0 still accepts it, and a
    numeric entry off it (no symbol in it) is refused."""
    DHChain(ONE_R, base=_translation_L(), tol=0)
    bad = _translation_L()
    bad[3, 3] = 2
    with pytest.raises(ValueError, match=r"^Expected base to be a rigid homogeneous transform with last row "
                                         r"\(0, 0, 0, 1\), got \(0, 0, 0, 2\)\.$"):
        DHChain(ONE_R, base=bad)


def test_tool_is_checked_with_the_chains_tol():
    tool = np.eye(4)
    tool[:3, :3] = np.round(rot_z(0.3), 4)                      # a rotation typed at 4 decimals
    DHChain(ONE_R, tool=tool, tol=1e-3)
    with pytest.raises(ValueError, match=r"^Expected tool to be a rigid homogeneous transform"):
        DHChain(ONE_R, tool=tool)


def test_repr_names_the_joints():
    assert repr(DHChain(TABLE2)) == "DHChain(PPR, n=3)"
    assert repr(DHChain(ONE_R)) == "DHChain(R, n=1)"


def test_table_and_markdown_take_joint_values():
    chain = DHChain([(0, 1, 0, 0, "R"), (sp.pi / 2, 0, 0, 0, "P")])
    x = sp.Symbol("x")
    assert chain.table([sp.Rational(1, 2), x]) == sp.Matrix([[0, 1, 0, sp.Rational(1, 2)], [sp.pi / 2, 0, x, 0]])
    assert chain.to_markdown([sp.Rational(1, 2), x]) == (
        "| $i$ | $\\alpha_i$ | $a_i$ | $d_i$ | $\\theta_i$ |\n"
        "|---|---|---|---|---|\n"
        "| 1 | $0$ | $1$ | $0$ | $\\frac{1}{2}$ |\n"
        "| 2 | $\\frac{\\pi}{2}$ | $0$ | $x$ | $0$ |")


def test_fk_and_transforms_simplify_only_when_asked():
    """Planar 2R: the product form unless simplify=True, then cos(q1 + q2); numbers
    ignore simplify; with a tool, wTn stays wTn."""
    q1, q2 = joint_symbols(2)
    chain = DHChain([(0, 1, 0, 0, "R"), (0, 1, 0, 0, "R")], tool=_translation_L(1))
    product = -sp.sin(q1) * sp.sin(q2) + sp.cos(q1) * sp.cos(q2)
    assert chain.fk([q1, q2])[0, 0] == product and chain.transforms([q1, q2])[2][0, 0] == product
    assert chain.transforms([q1, q2])[0] == sp.eye(4) and isinstance(chain.transforms([q1, q2])[0], sp.MatrixBase)
    assert chain.fk([q1, q2], simplify=True)[0, 0] == sp.cos(q1 + q2)
    poses = chain.transforms([q1, q2], simplify=True)
    assert poses[1] == dh_matrix(0, 1, 0, q1)
    assert poses[2][0, 3] == sp.cos(q1) + sp.cos(q1 + q2)                  # wT2, without the tool
    assert poses[3][0, 3] == sp.cos(q1) + 2 * sp.cos(q1 + q2)              # wTe = wT2 Tx(1)
    np.testing.assert_allclose(chain.fk([0.0, 0.0], simplify=True)[:3, 3], [3, 0, 0])


def test_link_transform_index_checks():
    chain = DHChain(TABLE2).subs({L: 1})
    np.testing.assert_allclose(chain.link_transform(1, 0.5), dh_product(-np.pi / 2, 0, 0.5, 0), atol=1e-15)
    for bad in (True, 1.5, 0, 4, "1"):
        with pytest.raises(ValueError, match=r"^Expected a link index i in 1\.\.3, got "):
            chain.link_transform(bad, 0.0)


def test_link_parameters_default_to_q_zero_and_exact():
    link = DHLink(0, 1, sp.Rational(1, 2), sp.pi / 4, "R")
    assert link.parameters() == (0, 1, sp.Rational(1, 2), sp.pi / 4)
    assert DHLink(0, 1, 0, 0, "P").exact_parameters() == (0, 1, 0, 0)
    exact = DHLink(0, 1, 0, 0, "P").exact_parameters(2)
    assert exact == (0, 1, 2, 0) and all(isinstance(v, sp.Integer) for v in exact)


def test_link_names_q_in_its_messages():
    link = DHLink(0, L, 0, 0, "R")
    for call in (link.exact_parameters, link.transform):
        with pytest.raises(ValueError, match=r"^Expected q to be a finite real number, got nan\.$"):
            call(float("nan"))
    with pytest.raises(ValueError, match=r"^Expected numeric link parameters for a numeric transform, got DHLink\(.*\); "
                                         r"substitute the symbols first \(DHChain\.subs\)\.$"):
        link.transform(0.1, symbolic=False)
