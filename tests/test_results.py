"""robotics1.results: the one result vocabulary, field by field."""

import dataclasses

import numpy as np
import pytest

from robotics1.results import InverseSolution, format_values


def test_format_values_rounds_and_hides_negative_zero():
    assert format_values((-0.0, 1.23456, -2.5)) == "(0.0000, 1.2346, -2.5000)"
    assert format_values([np.float64(0.5)], decimals=2) == "(0.50)"
    assert format_values(()) == "()"


def test_fields_are_plain_immutable_values():
    sol = InverseSolution(kind="singular", solutions=[np.array([-0.0, 1])], free=["t"],
                          fixed=[("a", np.float64(-0.0)), ("b", 2)], reason="why", measure=np.float64(-0.0),
                          tol=np.float64(1e-9))
    assert sol.solutions == ((0.0, 1.0),) and isinstance(sol.solutions[0][0], float)
    assert str(sol.solutions[0][0]) == "0.0"                 # -0.0 became 0.0
    assert sol.free == ("t",) and sol.fixed == (("a", 0.0), ("b", 2.0))
    assert str(sol.fixed[0][1]) == "0.0" and isinstance(sol.fixed[1][1], float)
    assert sol.measure == 0.0 and str(sol.measure) == "0.0" and type(sol.measure) is float
    assert sol.tol == 1e-9 and type(sol.tol) is float
    assert sol.reason == "why"
    with pytest.raises(dataclasses.FrozenInstanceError):
        sol.measure = 1.0
    assert hash(sol) == hash(InverseSolution(kind="singular", solutions=((0.0, 1.0),), free=("t",),
                                             fixed=(("a", 0.0), ("b", 2.0)), reason="why", tol=1e-9))


def test_defaults():
    sol = InverseSolution(kind="none")
    assert (sol.solutions, sol.free, sol.fixed, sol.reason, sol.measure, sol.tol) == ((), (), (), "", 0.0, 0.0)
    assert InverseSolution.KINDS == ("regular", "singular", "none")


@pytest.mark.parametrize("kind", ["Regular", "singular-infinite", "", None])
def test_kind_must_be_one_of_the_kinds(kind):
    with pytest.raises(ValueError, match=r"^Expected kind to be one of 'regular', 'singular', 'none', got "):
        InverseSolution(kind=kind)


def test_regular_singular_and_none():
    regular = InverseSolution(kind="regular", solutions=((1.0,),))
    singular = InverseSolution(kind="singular", free=("t",), fixed=(("c", 0.5),))
    none = InverseSolution(kind="none")
    assert (regular.is_regular, singular.is_regular, none.is_regular) == (True, False, False)
    assert (regular.is_singular, singular.is_singular, none.is_singular) == (False, True, False)


def test_value_of_and_free_value():
    sol = InverseSolution(kind="singular", free=("t", "u"), fixed=(("c", 0.5), ("d", -1.0)))
    assert sol.value_of("c") == 0.5 and sol.value_of("d") == -1.0
    with pytest.raises(ValueError, match=r"^Expected one of the fixed names \['c', 'd'\], got 'e'\.$"):
        sol.value_of("e")
    assert sol.free_value(2) == 2 and sol.free_value(0.25) == 0.25
    with pytest.raises(ValueError, match=r"^Expected t to be a finite real number, got nan\.$"):
        sol.free_value(float("nan"))
    with pytest.raises(ValueError, match=r"^Expected a result with a free parameter, got kind 'none' \(free = \(\)\)\.$"):
        InverseSolution(kind="none").free_value(0.0)


def test_describe_and_str():
    two = InverseSolution(kind="regular", solutions=((1.0, -0.0), (2.0, 3.14159)), reason="r")
    assert two.describe() == "regular: (1.0000, 0.0000)  and  (2.0000, 3.1416)"
    assert two.describe(decimals=1) == "regular: (1.0, 0.0)  and  (2.0, 3.1)"
    assert str(two) == "regular: (1.0000, 0.0000)  and  (2.0000, 3.1416)  [r]"
    free = InverseSolution(kind="singular", free=("q1", "q5"), fixed=(("q2", 1.5), ("q3", 0.0)), reason="s")
    assert free.describe() == "singular: q1, q5 free, q2 = 1.5000, q3 = 0.0000"
    assert free.describe(2) == "singular: q1, q5 free, q2 = 1.50, q3 = 0.00"
    assert InverseSolution(kind="none", reason="out").describe() == "none: no solution"
    assert str(InverseSolution(kind="none", reason="out")) == "none: no solution  [out]"


def test_the_base_family_checks_then_leaves_the_formula_to_the_problem():
    with pytest.raises(NotImplementedError):
        InverseSolution(kind="singular", free=("t",)).family(0.0)
    with pytest.raises(ValueError, match="Expected t to be a finite real number"):
        InverseSolution(kind="singular", free=("t",)).family(float("nan"))
