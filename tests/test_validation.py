"""robotics1.validation: each check, its accepted inputs, its refusals and its message."""

import numpy as np
import pytest
import sympy as sp

from robotics1 import validation as v
from robotics1._backend import inputs

x = sp.Symbol("x")


def test_short_cuts_long_reprs_to_width():
    assert v.short("a" * 10) == repr("a" * 10)
    text = v.short("a" * 100)
    assert len(text) == 80 and text.endswith("...") and text.startswith("'aaa")
    assert v.short("a" * 78) == repr("a" * 78)            # 80 characters with the quotes: kept whole
    assert v.short("a" * 79) == repr("a" * 79)[:77] + "..."
    assert v.short(list(range(50)), width=10) == "[0, 1, ..."


@pytest.mark.parametrize("value, expected, typ", [
    (2, 2, int), (np.int64(3), 3, int), (0.5, 0.5, float), (np.float32(0.5), 0.5, float),
    (np.array(1.5), 1.5, float), (np.array(2), 2, int), (sp.Rational(1, 2), sp.Rational(1, 2), sp.Rational),
    (x, x, sp.Symbol)])
def test_real_keeps_the_type(value, expected, typ):
    got = v.real(value, "x")
    assert got == expected and isinstance(got, typ)


@pytest.mark.parametrize("bad", [True, np.bool_(False), None, "1", 1j, [1.0], float("inf"), float("-inf"),
                                 float("nan"), sp.nan, sp.zoo, sp.oo, -sp.oo, sp.I, x + sp.oo])
def test_real_refuses(bad):
    with pytest.raises(ValueError, match=r"^Expected y to be a finite real number, got .*\.$"):
        v.real(bad, "y")


def test_number_evaluates_exact_constants_and_refuses_symbols():
    assert v.number(sp.sqrt(2), "a") == pytest.approx(2 ** 0.5) and type(v.number(3, "a")) is float
    with pytest.raises(ValueError, match=r"^Expected a to be a number \(not a free symbol\), got x\.$"):
        v.number(x, "a")


def test_positive_and_non_negative():
    assert v.positive(1, "p") == 1 and v.positive(1e-300, "p") == 1e-300
    assert v.positive(0, "p", allow_zero=True) == 0 and v.positive(0.0, "p", allow_zero=True) == 0.0
    for bad in (0, 0.0, -1e-300):
        with pytest.raises(ValueError, match=r"^Expected p to be positive, got "):
            v.positive(bad, "p")
    with pytest.raises(ValueError, match=r"^Expected p to be non-negative, got -1\.$"):
        v.positive(-1, "p", allow_zero=True)
    L = sp.Symbol("L", positive=True)
    assert v.positive(L, "L") is L and v.positive(x, "x") is x           # not known to be <= 0: accepted
    assert v.positive(sp.Integer(0), "p", allow_zero=True) == 0
    nonneg = sp.Symbol("n", nonnegative=True)
    with pytest.raises(ValueError, match=r"^Expected p to be positive, got 0\.$"):
        v.positive(sp.Integer(0), "p")
    assert v.positive(nonneg, "n", allow_zero=True) is nonneg
    with pytest.raises(ValueError, match=r"^Expected p to be non-negative, got -L\.$"):
        v.positive(-L, "p", allow_zero=True)
    with pytest.raises(ValueError, match=r"^Expected p to be positive, got -L\.$"):
        v.positive(-L, "p")


def test_tolerance():
    assert v.tolerance(0) == 0.0 and type(v.tolerance(0)) is float and v.tolerance(1e-9, "t") == 1e-9
    assert v.tolerance(sp.Rational(1, 2)) == 0.5
    for bad in (-1e-12, float("nan"), float("inf"), "1e-9", None, x):
        with pytest.raises(ValueError, match=r"^Expected t to be a finite real number >= 0, got .*\.$"):
            v.tolerance(bad, "t")
    with pytest.raises(ValueError, match=r"^Expected tol to be a finite real number >= 0, got -1\.$"):
        v.tolerance(-1)


def test_integer():
    assert v.integer(3, "n") == 3 and v.integer(3.0, "n") == 3 and type(v.integer(3.0, "n")) is int
    assert v.integer(sp.Integer(4), "n") == 4 and v.integer(np.int32(5), "n") == 5
    assert v.integer(2, "n", minimum=2) == 2
    with pytest.raises(ValueError, match=r"^Expected n to be a whole number >= 2, got 1\.$"):
        v.integer(1, "n", minimum=2)
    for bad in (2.5, True, "3", float("nan"), float("inf"), sp.Rational(1, 2), None):
        with pytest.raises(ValueError, match=r"^Expected n to be a whole number, got .*\.$"):
            v.integer(bad, "n")


def test_choice():
    assert v.choice("X", "axis", ("x", "y")) == "x" and v.choice("y", "axis", ("x", "y")) == "y"
    assert v.choice("Ab", "k", ("aB",)) == "aB"
    with pytest.raises(ValueError, match=r"^Expected k to be one of 'aB', got 'Ab'\.$"):
        v.choice("Ab", "k", ("aB",), case_insensitive=False)
    assert v.choice("aB", "k", ("aB",), case_insensitive=False) == "aB"
    with pytest.raises(ValueError, match=r"^Expected axis to be one of 'x', 'y', got 3\.$"):
        v.choice(3, "axis", ("x", "y"))
    with pytest.raises(ValueError, match=r"^Expected axis to be x or y, got 'z'\.$"):
        v.choice("z", "axis", ("x", "y"), what="x or y")


@pytest.mark.parametrize("value", [[1, 2, 3], (1, 2, 3), np.array([1, 2, 3]), np.array([[1], [2], [3]]),
                                   np.array([[1, 2, 3]]), sp.Matrix([1, 2, 3]), sp.Matrix([[1, 2, 3]])])
def test_vector_accepts_every_layout(value):
    assert [float(c) for c in v.vector(value, "p", 3)] == [1.0, 2.0, 3.0]


@pytest.mark.parametrize("value", [[1, 2], np.zeros((3, 3)), np.zeros((1, 1, 3)), sp.zeros(3, 3), {1, 2, 3},
                                   {"a": 1, "b": 2, "c": 3}, 3.0, "abc", range(3), np.zeros(4)])
def test_vector_refuses_the_rest(value):
    with pytest.raises(ValueError, match=r"^Expected p to hold 3 real numbers, got "):
        v.vector(value, "p", 3)


def test_vector_names_the_bad_component():
    with pytest.raises(ValueError, match=r"^Expected p\[2\] to be a finite real number, got nan\.$"):
        v.vector([0, 1, float("nan")], "p", 3)


def test_matrix():
    assert v.matrix([[1, 2], [3, 4]], "M", (2, 2)) == [[1, 2], [3, 4]]
    assert v.matrix(sp.Matrix([[x, 1]]), "M", (1, 2)) == [[x, 1]]
    with pytest.raises(ValueError, match=r"^Expected M to be a 2x2 matrix, got shape \(2, 3\)\.$"):
        v.matrix(np.zeros((2, 3)), "M", (2, 2))
    with pytest.raises(ValueError, match=r"^Expected M to be a 2x2 matrix, got shape \(1, 2\)\.$"):
        v.matrix(sp.Matrix([[1, 2]]), "M", (2, 2))
    with pytest.raises(ValueError, match=r"^Expected M to be a 2x2 matrix, got shape \(2,\)\.$"):
        v.matrix([[1, 2], [3]], "M", (2, 2))
    with pytest.raises(ValueError, match=r"^Expected M\[1, 0\] to be a finite real number, got 'a'\.$"):
        v.matrix([[1, 2], ["a", 4]], "M", (2, 2))


def test_value_range():
    assert v.value_range((0, 1), "r") == (0, 1) and v.value_range([1, 1], "r") == (1, 1)
    with pytest.raises(ValueError, match=r"^Expected r to be \(low, high\) with low < high, got \(1, 1\)\.$"):
        v.value_range((1, 1), "r", strict=True)
    assert v.value_range((0, 1), "r", strict=True) == (0, 1)
    with pytest.raises(ValueError, match=r"^Expected r to be \(low, high\) with low <= high, got \(2, 1\)\.$"):
        v.value_range((2, 1), "r")
    a, b = sp.symbols("a b")
    assert v.value_range((a, b), "r") == (a, b)                        # undecidable: accepted
    assert v.value_range((x, x + 1), "r", strict=True) == (x, x + 1)
    with pytest.raises(ValueError, match=r"low <= high, got \(x \+ 1, x\)"):
        v.value_range((x + 1, x), "r")
    with pytest.raises(ValueError, match=r"low < high, got \(x, x\)"):
        v.value_range((x, x), "r", strict=True)
    assert v.value_range((x, x), "r") == (x, x)
    for bad in (None, 3, (1, 2, 3), "ab"):
        with pytest.raises(ValueError, match=r"^Expected r to be a \(low, high\) pair, got |^Expected r low"):
            v.value_range(bad, "r")
    with pytest.raises(ValueError, match=r"^Expected r high to be a finite real number"):
        v.value_range((0, float("nan")), "r")


def test_real_refuses_infinities_inside_an_expression():
    """``-oo`` and ``zoo`` inside an expression whose realness sympy cannot decide
    (``x - oo`` is not ``x + oo``; ``x + zoo`` has no ``oo`` at all)."""
    for bad in (x - sp.oo, x + sp.zoo, sp.zoo * x):
        with pytest.raises(ValueError, match=r"^Expected y to be a finite real number, got .*\.$"):
            v.real(bad, "y")


def test_integer_takes_ints_too_large_for_a_float():
    big = 10 ** 400                                   # float(big) raises OverflowError
    assert v.integer(big, "n") == big and v.integer(sp.Integer(big), "n", minimum=0) == big


def test_matrix_refuses_nested_arrays_numpy_cannot_stack():
    """np.asarray raises ValueError for rows of different shapes that are arrays."""
    with pytest.raises(ValueError, match=r"^Expected M to be a 2x2 matrix, got shape None\.$"):
        v.matrix([np.zeros((2, 2)), np.zeros((2, 3))], "M", (2, 2))


def test_matrix_message_names_rows_then_columns():
    with pytest.raises(ValueError, match=r"^Expected M to be a 2x3 matrix, got shape \(3, 2\)\.$"):
        v.matrix(np.zeros((3, 2)), "M", (2, 3))


def test_refusal_messages_show_the_value_given():
    with pytest.raises(ValueError, match=r"^Expected p to hold 3 real numbers, got \(1, 2\)\.$"):
        v.vector((1, 2), "p", 3)
    with pytest.raises(ValueError, match=r"^Expected r to be a \(low, high\) pair, got 3\.$"):
        v.value_range(3, "r")


def test_vector_refuses_other_types_even_for_zero_components():
    for bad in (3.0, {1: 2}, "", set()):
        with pytest.raises(ValueError, match=r"^Expected p to hold 0 real numbers, got "):
            v.vector(bad, "p", 0)
    assert v.vector([], "p", 0) == []


@pytest.mark.parametrize("bad", [float("inf"), float("nan"), 1j, "1", None, True, [1.0], sp.oo, sp.I])
def test_real_refuses_what_is_not_a_finite_real(bad):
    """validation.real, and the same refusal through the one conversion (_backend.inputs)."""
    with pytest.raises(ValueError, match="Expected x to be a finite real number"):
        v.real(bad, "x")
    if not isinstance(bad, list):          # a list is a vector for inputs()
        with pytest.raises(ValueError, match="Expected x"):
            inputs({"x": bad})
