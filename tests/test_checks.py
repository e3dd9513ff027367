"""robotics1.checks.assert_printed and robotics1.printing: exact messages and formats."""

import re

import numpy as np
import pytest
import sympy as sp

from robotics1.checks import assert_printed
from robotics1.printing import matrix_text, print_matrix


def test_the_message_says_where_what_and_by_how_much():
    with pytest.raises(AssertionError) as err:
        assert_printed([[0.1, 0.2], [0.3, 0.4]], [[0.1, 0.2], [0.3, 0.41]], decimals=2, name="M")
    assert str(err.value) == ("M[1, 1]: computed 0.4 does not match the printed 0.41 at 2 decimals "
                              "(|difference| 0.01 > 0.005).")
    with pytest.raises(AssertionError) as err:
        assert_printed(0.35, 0.3536, decimals=4)
    assert str(err.value) == ("value: computed 0.35 does not match the printed 0.3536 at 4 decimals "
                              "(|difference| 0.0036 > 5e-05).")
    with pytest.raises(AssertionError, match=re.escape("v[0]: computed 3 does not match")):
        assert_printed([3.0, 1.0], [2.0, 1.0], decimals=0, name="v")


def test_the_largest_difference_is_reported():
    with pytest.raises(AssertionError, match=re.escape("x[2]: computed 5 does not match the printed 1")):
        assert_printed([1.2, 1.0, 5.0], [1.0, 1.0, 1.0], decimals=0, name="x")


def test_sympy_values_are_evaluated_to_30_digits():
    assert_printed(sp.Rational(71, 250), 0.284, decimals=3)
    assert_printed(sp.Matrix([[sp.sqrt(2) / 2, 0]]), [[0.7071, 0]], decimals=4)
    assert_printed(sp.pi, 3.14159265358979, decimals=14)
    with pytest.raises(AssertionError):
        assert_printed(sp.pi, 3.1416, decimals=5)
    with pytest.raises(ValueError, match=r"^Expected J to be a number, got the expression 2\*x\.$"):
        assert_printed(2 * sp.Symbol("x"), 1.0, decimals=0, name="J")
    with pytest.raises(ValueError, match=r"^Expected value to be a number, got the expression Matrix"):
        assert_printed(sp.Matrix([sp.Symbol("y")]), [1.0], decimals=0)


def test_shapes_must_agree():
    with pytest.raises(ValueError, match=re.escape("R: computed shape (2,) differs from the printed shape (3,).")):
        assert_printed([1, 2], [1, 2, 3], decimals=0, name="R")
    with pytest.raises(ValueError, match=re.escape("value: computed shape () differs from the printed shape (1,).")):
        assert_printed(1.0, [1.0], decimals=0)


def test_slack_is_a_named_allowance():
    assert_printed(0.5e-4 + 1e-11, 0.0, decimals=4, slack=1e-10)
    with pytest.raises(AssertionError):
        assert_printed(0.5e-4 + 1e-11, 0.0, decimals=4, slack=0.0)
    assert_printed(0.5e-4, 0.0, decimals=4, slack=0.0)


def test_matrix_text_and_print_matrix(capsys):
    assert matrix_text([[0.5, -1e-17], [1.23456, -2.0]]) == "[[  0.5000   0.0000]\n [  1.2346  -2.0000]]"
    assert matrix_text([[1.0, 2.0]], decimals=1) == "[[  1.0   2.0]]"
    assert matrix_text(sp.Matrix([[sp.sqrt(2)]]), decimals=0) == "[[   1]]"
    assert matrix_text(np.array([-0.00004])) == "[  0.0000]"
    print_matrix([[1.0]])
    assert capsys.readouterr().out == "[[  1.0000]]\n"
    print_matrix([[1.0]], decimals=2)
    assert capsys.readouterr().out == "[[  1.00]]\n"


def test_sympy_values_are_evaluated_beyond_double_precision():
    """30 digits, then one rounding to a double: pi compares equal to math.pi even
    at a tolerance below one double's spacing."""
    import math
    assert_printed(sp.pi, math.pi, decimals=16, slack=0.0)
    assert_printed(sp.Matrix([[sp.pi, sp.E]]), [[math.pi, math.e]], decimals=16, slack=0.0)
    with pytest.raises(AssertionError):
        assert_printed(sp.pi, 3.141592653589792, decimals=16, slack=0.0)


def test_sympy_values_are_evaluated_to_30_digits_then_rounded_once():
    """sympy's 15 digits (53 bits) of sqrt(19) are one double off the correctly
    rounded math.sqrt(19) (IEEE square root); 30 digits (103 bits) round to it.
    1 + 2^-53 + 2^-105 lies above the midpoint between 1 and the next double by
    less than 30 digits resolve: its 30-digit value is the midpoint, rounded to 1."""
    import math
    assert_printed(sp.sqrt(19), math.sqrt(19), decimals=16, slack=0.0)
    assert_printed(sp.Matrix([[sp.sqrt(19)]]), [[math.sqrt(19)]], decimals=16, slack=0.0)
    above_midpoint = 1 + sp.Rational(1, 2**53) + sp.Rational(1, 2**105)
    assert_printed(above_midpoint, 1.0, decimals=16, slack=0.0)
    assert_printed(sp.Matrix([[above_midpoint]]), [[1.0]], decimals=16, slack=0.0)


def test_a_list_of_sympy_numbers_is_compared_as_floats():
    assert_printed([sp.sqrt(2) / 2, sp.Integer(1)], [0.7071, 1.0], decimals=4)
    with pytest.raises(AssertionError, match=re.escape("v[0]: computed 0.707107 does not match the printed 0.7072")):
        assert_printed([sp.sqrt(2) / 2, sp.Integer(1)], [0.7072, 1.0], decimals=4, name="v")


def test_printed_values_may_be_exact_decimals():
    """The printed digits as Decimal (or sympy) numbers, exactly as typed, are compared as floats."""
    from decimal import Decimal
    assert_printed(0.35355339, Decimal("0.3536"), decimals=4)
    assert_printed([0.5, -0.70710678], [Decimal("0.5000"), Decimal("-0.7071")], decimals=4)
    with pytest.raises(AssertionError, match=re.escape("x: computed 0.354 does not match the printed 0.3536")):
        assert_printed(0.354, sp.Rational(3536, 10000), decimals=4, name="x")


def test_assert_printed_tolerance_is_half_a_unit_in_the_last_place():
    assert_printed(0.35355, 0.3536, decimals=4)
    assert_printed(0.35365, 0.3536, decimals=4)          # exactly half-way passes
    with pytest.raises(AssertionError, match=r"R\[1\]: computed 0.3538"):
        assert_printed([0.1, 0.3538], [0.1, 0.3536], decimals=4, name="R")
    assert_printed(sp.Rational(71, 250), 0.284, decimals=3)
    with pytest.raises(ValueError, match="computed shape"):
        assert_printed([1, 2], [1, 2, 3], decimals=0)
    with pytest.raises(ValueError, match="Expected value to be a number"):
        assert_printed(sp.Symbol("x"), 1.0, decimals=0)


def test_assert_printed_tolerance_is_not_larger_than_half_a_unit():
    """A value 1.2 half-units off fails: a doubled tolerance would let it pass."""
    for decimals in (0, 3, 4):
        half = 0.5 * 10.0 ** -decimals
        assert_printed(half, 0.0, decimals=decimals)                     # on the edge: passes
        with pytest.raises(AssertionError, match="does not match the printed"):
            assert_printed(1.2 * half, 0.0, decimals=decimals)
        with pytest.raises(AssertionError):
            assert_printed([0.0, -1.2 * half], [0.0, 0.0], decimals=decimals)
    with pytest.raises(AssertionError):                                  # the slack is 1e-12, not more
        assert_printed(0.5e-4 + 1e-11, 0.0, decimals=4)
