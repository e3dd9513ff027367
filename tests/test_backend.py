"""robotics1._backend: the dispatch and the one conversion, piece by piece."""

import numpy as np
import pytest
import sympy as sp

from robotics1._backend import NUMERIC, SYMBOLIC, Backend, backend, inputs, is_symbolic

x = sp.Symbol("x")


def test_is_symbolic_looks_through_containers():
    assert is_symbolic(x) and is_symbolic(sp.Matrix([1])) and is_symbolic(sp.Integer(1))
    assert is_symbolic(1.0, [2.0, (3.0, [sp.pi])])
    assert is_symbolic(np.array([1, x], dtype=object)) and is_symbolic(np.array([[1], [x]], dtype=object))
    assert not is_symbolic(1, 2.0, [3, (4.0,)], np.array([1.0]), np.array([1, 2], dtype=object), "x", None)
    assert not is_symbolic()


def test_the_two_backends():
    assert (NUMERIC.name, NUMERIC.symbolic, SYMBOLIC.name, SYMBOLIC.symbolic) == ("numeric", False, "symbolic", True)
    assert repr(NUMERIC) == "Backend('numeric')" and repr(Backend("symbolic")) == "Backend('symbolic')"
    assert (NUMERIC.sin, NUMERIC.cos, NUMERIC.sqrt, NUMERIC.atan2, NUMERIC.pi) == (
        np.sin, np.cos, np.sqrt, np.arctan2, np.pi)
    assert (SYMBOLIC.sin, SYMBOLIC.cos, SYMBOLIC.sqrt, SYMBOLIC.atan2, SYMBOLIC.pi) == (
        sp.sin, sp.cos, sp.sqrt, sp.atan2, sp.pi)
    M = NUMERIC.matrix([[1, 2], [3, 4]])
    assert isinstance(M, np.ndarray) and M.dtype == np.float64 and M.tolist() == [[1.0, 2.0], [3.0, 4.0]]
    S = SYMBOLIC.matrix([[1, x]])
    assert isinstance(S, sp.MatrixBase) and S[0, 0] == 1 and isinstance(S[0, 0], sp.Integer)
    assert np.array_equal(NUMERIC.eye(3), np.eye(3)) and SYMBOLIC.eye(2) == sp.eye(2)
    assert isinstance(SYMBOLIC.eye(2), sp.MatrixBase)
    assert backend(1.0, 2) is NUMERIC and backend(1.0, x) is SYMBOLIC and backend() is NUMERIC


def test_simplify_only_touches_symbols():
    e = sp.sin(x) ** 2 + sp.cos(x) ** 2
    assert SYMBOLIC.simplify(e) == 1
    assert SYMBOLIC.simplify(sp.Matrix([[e, 2 * e]])) == sp.Matrix([[1, 2]])
    value = np.array([0.5])
    assert NUMERIC.simplify(value) is value


def test_inputs_converts_every_value_to_one_arithmetic():
    bk, (a, b, v, M) = inputs({"a": 2, "b": 0.5, "v": (1, 2.5), "M": np.array([[1, 2], [3, 4]])})
    assert bk is NUMERIC and (a, b) == (2.0, 0.5) and type(a) is float
    assert v == [1.0, 2.5] and all(type(c) is float for c in v)
    assert M == [[1.0, 2.0], [3.0, 4.0]] and type(M[0][0]) is float
    bk, (a, b, v, M) = inputs({"a": 2, "b": 0.5, "v": (1, x), "M": sp.Matrix([[1, sp.Rational(1, 2)]])})
    assert bk is SYMBOLIC and a == 2 and isinstance(a, sp.Integer)
    assert isinstance(b, sp.Float) and b == 0.5
    assert v == [1, x] and isinstance(v[0], sp.Integer)
    assert M == [[1, sp.Rational(1, 2)]] and isinstance(M[0][1], sp.Rational)
    bk, (a,) = inputs({"a": np.float64(0.25)})
    assert bk is NUMERIC and a == 0.25 and type(a) is float
    bk, (a,) = inputs({"a": np.array(3)})
    assert a == 3.0 and type(a) is float


def test_inputs_forced_arithmetic():
    bk, (a, v) = inputs({"a": 2, "v": [1.5, 3]}, symbolic=True)
    assert bk is SYMBOLIC and isinstance(a, sp.Integer) and isinstance(v[0], sp.Float) and isinstance(v[1], sp.Integer)
    bk, (a, b) = inputs({"a": sp.pi, "b": sp.Rational(1, 4)}, symbolic=False)
    assert bk is NUMERIC and a == np.pi and b == 0.25 and type(a) is float
    with pytest.raises(ValueError, match=r"^Expected q\[1\] to be a number \(not a free symbol\), got x\.$"):
        inputs({"q": [1, x]}, symbolic=False)
    with pytest.raises(ValueError, match=r"^Expected L to be a number \(not a free symbol\), got x\.$"):
        inputs({"L": x}, symbolic=False)
    bk, (a,) = inputs({"a": x}, symbolic=None)
    assert bk is SYMBOLIC and a is x


def test_inputs_checks_each_scalar_and_names_it():
    with pytest.raises(ValueError, match=r"^Expected M\[1\]\[0\] to be a finite real number, got nan\.$"):
        inputs({"M": [[1, 2], [float("nan"), 4]]})
    with pytest.raises(ValueError, match=r"^Expected v\[2\] to be a finite real number, got 'a'\.$"):
        inputs({"v": (1, 2, "a")})
    with pytest.raises(ValueError, match=r"^Expected S\[0\]\[1\] to be a finite real number, got zoo\.$"):
        inputs({"S": sp.Matrix([[1, sp.zoo]])})
    with pytest.raises(ValueError, match=r"^Expected c to be a finite real number, got True\.$"):
        inputs({"a": 1, "c": True})


def test_a_new_backend_is_built_from_its_name():
    """Backend(name) built now (NUMERIC and SYMBOLIC were built at import)."""
    sym, num = Backend("symbolic"), Backend("numeric")
    assert (sym.symbolic, num.symbolic) == (True, False)
    assert (sym.sin, sym.cos, sym.sqrt, sym.atan2, sym.pi) == (sp.sin, sp.cos, sp.sqrt, sp.atan2, sp.pi)
    assert (num.sin, num.cos, num.sqrt, num.atan2, num.pi) == (np.sin, np.cos, np.sqrt, np.arctan2, np.pi)
    assert isinstance(sym.matrix([[1]]), sp.MatrixBase) and isinstance(num.matrix([[1]]), np.ndarray)


def test_a_zero_dimensional_array_gives_its_scalar():
    """A 0-d array is its one scalar, a sympy number in an object array included
    (as in a 1-d object array): pi stays exact, a symbol makes the backend symbolic."""
    bk, (a, b) = inputs({"a": np.array(sp.pi, dtype=object), "b": np.array(sp.Rational(1, 2), dtype=object)})
    assert bk is SYMBOLIC and a is sp.pi and b == sp.Rational(1, 2)
    bk, (a,) = inputs({"a": np.array(x, dtype=object)})
    assert bk is SYMBOLIC and a is x
    bk, (a, b) = inputs({"a": np.array(3), "b": np.array(2.5, dtype=np.float32)})
    assert bk is NUMERIC and (a, b) == (3.0, 2.5) and type(a) is float and type(b) is float
    with pytest.raises(ValueError, match=r"^Expected a to be a finite real number, got True\.$"):
        inputs({"a": np.array(True)})


def test_dispatch_follows_the_inputs():
    q = sp.Symbol("q")
    assert backend(1.0, 2).name == "numeric"
    assert backend(1.0, q).name == "symbolic"
    assert is_symbolic([1.0, (2.0, sp.pi)])
    assert is_symbolic(np.array([1, q], dtype=object))
    assert not is_symbolic(np.array([1.0, 2.0]))
    assert isinstance(backend(q).matrix([[q]]), sp.Matrix)
    assert backend(0.0).matrix([[1]]).dtype == np.float64
