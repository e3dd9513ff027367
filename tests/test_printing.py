"""Tests of robotics1.printing: the one set of formatting helpers the chapters use (issue 19)."""

import numpy as np
import pytest
import sympy as sp
from IPython.display import Markdown

from robotics1.printing import (compact_trig, display_math, exact_tuple_latex, matrix_latex, matrix_text,
                                number_text, pose_columns_latex, result_box, result_markdown, tuple_latex,
                                tuple_text)


def test_number_text_never_prints_a_negative_zero():
    assert number_text(-1e-9) == "0.0000" and number_text(-0.0) == "0.0000"
    assert number_text(-2.5, 1) == "-2.5" and number_text(sp.Rational(1, 4), 2) == "0.25"
    assert number_text(sp.pi, 3) == "3.142"
    with pytest.raises(ValueError, match="decimals"):
        number_text(1.0, -1)


def test_tuples_as_text_and_latex():
    values = (1.97184, -1e-12, -0.78539)
    assert tuple_text(values) == "(1.9718, 0.0000, -0.7854)"
    assert tuple_latex(values, 2) == r"(1.97,\ 0.00,\ -0.79)"
    assert tuple_text(np.array([2.0, 4.0]), decimals=0) == "(2, 4)"


def test_exact_tuple_latex_keeps_symbols_and_writes_floats_short():
    q1 = sp.Symbol("q_1")
    assert exact_tuple_latex((q1 + 1, sp.Rational(3, 2))) == r"(q_{1} + 1, \frac{3}{2})"
    assert exact_tuple_latex((sp.Rational(3, 2), 2.0), fold_short_frac=True, brackets="[]") == "[3 / 2, 2]"
    with pytest.raises(ValueError, match="brackets"):
        exact_tuple_latex((1,), brackets="(")


def test_matrix_latex_entries_like_the_text():
    M = np.array([[0.86603, -1e-17], [0.0, 1.0]])
    assert matrix_latex(M) == r"\begin{pmatrix}0.8660 & 0.0000 \\ 0.0000 & 1.0000\end{pmatrix}"
    assert matrix_latex(M, zero="0") == r"\begin{pmatrix}0.8660 & 0 \\ 0 & 1.0000\end{pmatrix}"
    assert matrix_latex(M, zero="0", whole=True) == r"\begin{pmatrix}0.8660 & 0 \\ 0 & 1\end{pmatrix}"
    assert matrix_latex([1.0, 2.0], decimals=1) == r"\begin{pmatrix}1.0 & 2.0\end{pmatrix}"   # a vector: one row
    for entry, text in zip(np.round(M, 4).ravel(), matrix_text(M).replace("[", " ").replace("]", " ").split()):
        assert float(text) == entry + 0.0
    with pytest.raises(ValueError):
        matrix_latex([[sp.Symbol("x")]])


def test_pose_columns_latex_by_columns():
    a = sp.Symbol("a")
    T = sp.Matrix([[sp.cos(a) ** 2 + sp.sin(a) ** 2, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]])
    tex = pose_columns_latex(T, "c")
    assert tex.startswith(r"$$\begin{gathered} x_c = \left(\begin{matrix}1\\0\\0\end{matrix}\right)")
    assert r"{}^w\boldsymbol{p}_c = \left(\begin{matrix}1\\2\\3\end{matrix}\right)" in tex and tex.endswith("$$")


def test_compact_trig_writes_the_solution_notation():
    a, b = sp.symbols("alpha beta")
    M = sp.Matrix([[sp.cos(a) * sp.sin(b), sp.cos(b)]])
    assert compact_trig(M, a, b) == sp.Matrix([[sp.Symbol("c_alpha") * sp.Symbol("s_beta"), sp.Symbol("c_beta")]])
    assert compact_trig(M, a) == sp.Matrix([[sp.Symbol("c_alpha") * sp.sin(b), sp.cos(b)]])


def test_result_box_is_a_marked_admonition():
    body = display_math("x = 1", "y = 2")
    assert body == "$$\nx = 1\n$$\n$$\ny = 2\n$$"
    text = result_markdown("Result — Step 1", body)
    assert text == "```{admonition} Result — Step 1\n:class: result\n" + body + "\n```"
    box = result_box("Result — Step 1", body)
    assert isinstance(box, Markdown) and box.data == text
    for bad in ("", "two\nlines", None):
        with pytest.raises(ValueError, match="title"):
            result_markdown(bad, "x")


def test_defaults_and_the_names_in_the_messages():
    """Four decimals by default, the matrix named M and the decimals named in the messages,
    the frame c by default (what robotics1 solve and the chapters rely on)."""
    import sympy as sp

    from robotics1.printing import matrix_latex, matrix_rows_text, number_text, pose_columns_latex, tuple_latex

    assert matrix_rows_text([[0.123456, -2.0]]) == "  [ 0.1235  -2.0000]"
    assert matrix_rows_text([[1.0], [-10.5]], indent="") == "[  1.0000]\n[-10.5000]"
    assert tuple_latex((0.123456, 2)) == r"(0.1235,\ 2.0000)"
    assert number_text(-0.0) == "0.0000" and number_text(-0.00004, 4) == "0.0000" and number_text(-0.5, 0) == "0" and number_text(-1.5, 0) == "-2"
    assert "x_c" in pose_columns_latex(sp.eye(4)) and r"{}^w\boldsymbol{p}_c" in pose_columns_latex(sp.eye(4))
    for bad in (lambda: matrix_latex([["a"]]), lambda: matrix_rows_text([["a"]])):
        with pytest.raises(ValueError, match=r"Expected M\[0\]\[0\] to be a finite real number"):
            bad()
    with pytest.raises(ValueError, match="Expected decimals to be a whole number >= 0, got -1."):
        number_text(1.0, -1)
    with pytest.raises(ValueError, match="Expected decimals to be a whole number >= 0, got -1."):
        matrix_latex([[1.0]], decimals=-1)
