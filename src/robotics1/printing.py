r"""Printing numbers the way the exam's solution prints them: as text and as LaTeX.

One set of helpers for every chapter: a number, a tuple and a matrix at the
solution's decimals (``-0.0000`` shown as ``0.0000``), as text
(:func:`number_text`, :func:`tuple_text`, :func:`matrix_text`) or LaTeX
(:func:`tuple_latex`, :func:`exact_tuple_latex`, :func:`matrix_latex`, :func:`pose_columns_latex`,
:func:`compact_trig`), and the result box that ends every step
(:func:`result_markdown`, :func:`result_box`, with :func:`display_math` for
its formulas), typeset whole and marked (a MyST ``admonition`` of class
``result``, which the book and jupyterlab-myst render).

Examples
--------
>>> print_matrix([[0.5, -0.70710678], [1e-17, 1.0]])
[[  0.5000  -0.7071]
 [  0.0000   1.0000]]
>>> tuple_text([1.97184, -0.00001, 2.5])
'(1.9718, 0.0000, 2.5000)'
>>> print(matrix_latex([[0.5, -1e-17], [0, 1]], decimals=2))
\begin{pmatrix}0.50 & 0.00 \\ 0.00 & 1.00\end{pmatrix}
"""

from __future__ import annotations

import numpy as np

from ._backend import inputs
from .validation import integer

__all__ = ["number_text", "tuple_text", "tuple_latex", "exact_tuple_latex", "matrix_text", "matrix_rows_text", "print_matrix", "matrix_latex",
           "pose_columns_latex", "compact_trig", "display_math", "result_markdown", "result_box"]


def _numbers(values, name: str) -> np.ndarray:
    _, (rows,) = inputs({name: values}, symbolic=False)
    return np.array(rows)   # floats already (the numeric backend)


def number_text(x, decimals: int = 4) -> str:
    """The number ``x`` with ``decimals`` decimals, ``-0.0000`` shown as ``0.0000``.

    >>> number_text(-0.00004), number_text(2.62199, 3), number_text(-1.5, 0)
    ('0.0000', '2.622', '-2')
    """
    decimals = integer(decimals, "decimals", minimum=0)
    text = f"{float(x):.{decimals}f}"
    return text[1:] if text.startswith("-") and float(text) == 0 else text   # -0.0000 -> 0.0000


def tuple_text(values, decimals: int = 4, sep: str = ", ") -> str:
    """The numbers ``values`` as a tuple, each by :func:`number_text`: ``(a, b, c)``.

    >>> tuple_text((1.0, -2.0), decimals=1)
    '(1.0, -2.0)'
    """
    return "(" + sep.join(number_text(v, decimals) for v in values) + ")"


def tuple_latex(values, decimals: int = 4) -> str:
    r"""The numbers ``values`` as a LaTeX tuple, spaced for display: ``(a,\ b,\ c)``.

    >>> print(tuple_latex((1.5708, 4, -0.0), decimals=4))
    (1.5708,\ 4.0000,\ 0.0000)
    """
    return tuple_text(values, decimals, sep=r",\ ")


def exact_tuple_latex(values, fold_short_frac: bool = False, brackets: str = "()") -> str:
    r"""The exact values (sympy expressions; a float as ``:g``) as a LaTeX tuple: ``(a, b)``.

    ``fold_short_frac`` writes a short fraction inline (``3 \pi / 4``);
    ``brackets`` are the opening and closing characters (``"[]"`` for an interval).

    >>> import sympy as sp
    >>> exact_tuple_latex((sp.Integer(2), -sp.pi / 4, sp.Symbol("q_1")))
    '(2, - \\frac{\\pi}{4}, q_{1})'
    >>> exact_tuple_latex((-3 * sp.pi / 4, 0.5), fold_short_frac=True, brackets="[]")
    '[- 3 \\pi / 4, 0.5]'
    """
    import sympy as sp

    if len(brackets) != 2:
        raise ValueError(f"Expected brackets to be two characters (opening, closing), got {brackets!r}.")

    def tex(v):
        return f"{v:g}" if isinstance(v, float) else sp.latex(sp.sympify(v), fold_short_frac=fold_short_frac)

    return brackets[0] + ", ".join(tex(v) for v in values) + brackets[1]


def matrix_text(M, decimals: int = 4) -> str:
    """The numeric matrix ``M`` (array, nested lists or sympy Matrix without
    free symbols) as text, each entry rounded to ``decimals`` decimals in a
    column of fixed width (``-0.0000`` shown as ``0.0000``)."""
    decimals = integer(decimals, "decimals", minimum=0)
    _, (rows,) = inputs({"M": M}, symbolic=False)
    A = np.round(np.array(rows), decimals) + 0.0  # floats already (numeric backend)
    width = decimals + 4
    return np.array2string(A, formatter={"float": lambda x: f"{x:{width}.{decimals}f}"})


def matrix_rows_text(M, decimals: int = 4, indent: str = "  ") -> str:
    """The numeric matrix ``M`` as indented rows ``[a  b  c]``, each entry by :func:`number_text`
    and right-aligned to the widest (what ``robotics1 solve`` prints).

    >>> print(matrix_rows_text([[1.0, -0.5], [0.25, 10.0]], decimals=2))
      [ 1.00  -0.50]
      [ 0.25  10.00]
    """
    texts = [[number_text(v, decimals) for v in row] for row in np.atleast_2d(_numbers(M, "M"))]
    width = max(len(t) for row in texts for t in row)
    return "\n".join(indent + "[" + "  ".join(t.rjust(width) for t in row) + "]" for row in texts)


def print_matrix(M, decimals: int = 4) -> None:
    """Print :func:`matrix_text` of ``M``."""
    print(matrix_text(M, decimals))


def matrix_latex(M, decimals: int = 4, zero: str | None = None, whole: bool = False) -> str:
    r"""The numeric matrix (or vector, as one row) ``M`` as a LaTeX ``pmatrix`` at ``decimals``.

    Each entry by :func:`number_text`; with ``zero`` given, an entry that
    rounds to zero is written ``zero`` instead (e.g. ``"0"``); with ``whole``,
    an entry that is exactly a whole number is written without decimals (the
    last row ``0 0 0 1`` of a pose).

    >>> print(matrix_latex([[1.0, 1e-9], [0.25, -1.0]], decimals=2, zero="0"))
    \begin{pmatrix}1.00 & 0 \\ 0.25 & -1.00\end{pmatrix}
    >>> print(matrix_latex([[0.5, 1e-9], [0, 1]], decimals=2, zero="0", whole=True))
    \begin{pmatrix}0.50 & 0 \\ 0 & 1\end{pmatrix}
    """
    A = np.atleast_2d(_numbers(M, "M"))
    decimals = integer(decimals, "decimals", minimum=0)

    def entry(x):
        if whole and float(x).is_integer():
            return number_text(x, 0)
        text = number_text(x, decimals)
        return zero if zero is not None and float(text) == 0 else text

    rows = [" & ".join(entry(x) for x in row) for row in A]
    return r"\begin{pmatrix}" + r" \\ ".join(rows) + r"\end{pmatrix}"


def pose_columns_latex(T, frame: str = "c") -> str:
    r"""A 4x4 pose as its columns (the axes of the frame and its origin), two per line.

    Displayed math (``$$...$$``), each column simplified with ``trigsimp``:
    it fits a page where the whole matrix would not.

    >>> import sympy as sp
    >>> print(pose_columns_latex(sp.eye(4), "b"))  # doctest: +NORMALIZE_WHITESPACE
    $$\begin{gathered} x_b = \left(\begin{matrix}1\\0\\0\end{matrix}\right),
    \qquad y_b = \left(\begin{matrix}0\\1\\0\end{matrix}\right) \\[4pt]
    z_b = \left(\begin{matrix}0\\0\\1\end{matrix}\right),
    \qquad {}^w\boldsymbol{p}_b = \left(\begin{matrix}0\\0\\0\end{matrix}\right) \end{gathered}$$
    """
    import sympy as sp

    def col(v):
        tex = sp.latex(sp.Matrix(v).applyfunc(sp.trigsimp))
        return tex.replace("\\left[", "\\left(").replace("\\right]", "\\right)")

    T = sp.Matrix(T)
    x, y, z, p = (T[:3, k] for k in range(4))
    return (rf"$$\begin{{gathered}} x_{frame} = {col(x)}, \qquad y_{frame} = {col(y)} \\[4pt]"
            rf" z_{frame} = {col(z)}, \qquad {{}}^w\boldsymbol{{p}}_{frame} = {col(p)} \end{{gathered}}$$")


def compact_trig(M, *angles):
    """``M`` with ``cos x`` and ``sin x`` of each symbol ``x`` of ``angles``
    written ``c_x`` and ``s_x``, the solution's notation (for display only:
    derive with ``M`` itself).

    >>> import sympy as sp
    >>> a = sp.Symbol("alpha")
    >>> compact_trig(sp.Matrix([[sp.cos(a), -sp.sin(a)]]), a)
    Matrix([[c_alpha, -s_alpha]])
    """
    import sympy as sp

    names = {sp.cos: "c", sp.sin: "s"}
    return M.subs({f(a): sp.Symbol(f"{n}_{a.name}") for a in angles for f, n in names.items()})


def display_math(*formulas: str) -> str:
    r"""Each LaTeX formula as a displayed block (``$$`` on the lines around it), one after the other.

    >>> print(display_math("a = 1", r"b \neq 0"))
    $$
    a = 1
    $$
    $$
    b \neq 0
    $$
    """
    return "\n".join(f"$$\n{f}\n$$" for f in formulas)


def result_markdown(title: str, body: str) -> str:
    """The MyST of a step's result box: an ``admonition`` titled ``title``, of class ``result``.

    ``body`` is MyST (text, ``$math$``, :func:`display_math`, tables).

    >>> print(result_markdown("Result — Step 1", "$x = 1$"))
    ```{admonition} Result — Step 1
    :class: result
    $x = 1$
    ```
    """
    if not isinstance(title, str) or not title.strip() or "\n" in title:
        raise ValueError(f"Expected title to be one line of text, got {title!r}.")
    return f"```{{admonition}} {title}\n:class: result\n{body}\n```"


def result_box(title: str, body: str):
    """:func:`result_markdown` as an ``IPython.display.Markdown`` output, to end a cell with.

    The cell's metadata ``{"mystnb": {"markdown_format": "myst"}}`` makes the
    book render it as MyST (the box, its math and tables).
    """
    from IPython.display import Markdown

    return Markdown(result_markdown(title, body))
