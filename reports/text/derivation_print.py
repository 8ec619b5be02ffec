"""SymPy expressions as the report prints them: LaTeX and MathML items, and long equations
broken into aligned rows.

Every math item is a dict ``{"latex": str, "mathml": str}``: ``latex`` without ``$`` delimiters,
with dot notation for time derivatives (:func:`sympy.physics.vector.printing.vlatex`); ``mathml``
presentation MathML (rate symbols such as ``x1_dot`` print as an x with a dot accent) wrapped in
``<math xmlns=...>`` (``display="block"`` unless *inline*).  :mod:`reports.text.derivation_doc`
assembles the document from these pieces.
"""

from __future__ import annotations

import re
from functools import cache

import sympy as sp
from sympy.physics.vector.printing import vlatex
from sympy.printing.mathml import MathMLPresentationPrinter

from elevib.reports.text.mathml import MATHML_NS
from elevib.reports.text.unicode_math import GREEK, bold_letters

_ACCENTS = {"dot": "\u02d9", "ddot": "\u00a8"}


class _DotPrinter(MathMLPresentationPrinter):
    """Presentation MathML in which ``x1_dot`` prints as x&#775;<sub>1</sub>, ``theta_ddot`` as
    a theta with two dots, and so on (sympy's own printer would subscript the word "dot")."""

    def _print_Symbol(self, sym, style="plain"):  # noqa: D102 - sympy printer hook
        if sym.name.startswith("z_"):  # z_x1 -> z with subscript x_1
            sub = self.dom.createElement("msub")
            mi = self.dom.createElement("mi")
            mi.appendChild(self.dom.createTextNode("z"))
            sub.appendChild(mi)
            sub.appendChild(self._print(sp.Symbol(sym.name[2:])))
            return sub
        base, _, order = sym.name.rpartition("_")
        if order not in _ACCENTS or not base:
            return super()._print_Symbol(sym, style)
        letters = base.rstrip("0123456789")
        digits = base[len(letters) :]
        dom = self.dom
        mi = dom.createElement("mi")
        mi.appendChild(dom.createTextNode(GREEK.get(letters, letters)))
        mo = dom.createElement("mo")
        mo.appendChild(dom.createTextNode(_ACCENTS[order]))
        over = dom.createElement("mover")
        over.setAttribute("accent", "true")
        over.appendChild(mi)
        over.appendChild(mo)
        if not digits:
            return over
        sub = dom.createElement("msub")
        sub.appendChild(over)
        mn = dom.createElement("mn")
        mn.appendChild(dom.createTextNode(digits))
        sub.appendChild(mn)
        return sub


_PRINTER = _DotPrinter({"order": "none"})
_PRINTER_SORTED = _DotPrinter({})


def mathml_fragment(expr: sp.Basic, keep_order: bool = False) -> str:
    """Presentation MathML of a plain-symbol expression, without the ``<math>`` wrapper.

    Cached (an expression is its own key: SymPy compares structurally; a matrix is keyed by its
    immutable copy): the document prints each of its ~200 distinct expressions three times on
    average.
    """
    return _mathml(sp.sympify(expr), keep_order)


@cache
def _mathml(expr: sp.Basic, keep_order: bool) -> str:
    """:func:`mathml_fragment` of a hashable expression."""
    return (_PRINTER if keep_order else _PRINTER_SORTED).doprint(expr)


def wrap(fragment: str, block: bool = True) -> str:
    """Wrap a MathML fragment in a ``<math>`` element (block or inline); the hyphen that sympy
    prints as an operator becomes a true minus sign."""
    fragment = fragment.replace("<mo>-</mo>", "<mo>&#x2212;</mo>")
    display = ' display="block"' if block else ""
    return f'<math xmlns="{MATHML_NS}"{display}>{fragment}</math>'


@cache
def _back_map() -> dict:
    """Plain symbols -> time functions and their derivatives (for dot notation in LaTeX)."""
    from elevib.derivation.model import COORDINATES, INPUTS, q, qd, qdd, t, u, ud

    back: dict = {}
    for k, f in enumerate(COORDINATES):
        back[q[k]], back[qd[k]], back[qdd[k]] = f, f.diff(t), f.diff(t, 2)
    for k, f in enumerate(INPUTS):
        back[u[k]], back[ud[k]] = f, f.diff(t)
    return back


@cache
def _forward_map() -> dict:
    """Time functions and their derivatives -> plain symbols (the inverse of :func:`_back_map`).

    A structural replacement (``xreplace``), much faster than ``subs``; the checks of
    :func:`reports.text.derivation_doc.build` compare the result with
    :func:`derivation.model.to_symbols`'s equations.
    """
    return {v: k for k, v in _back_map().items()}


def plain(expr: sp.Basic) -> sp.Basic:
    """Replace time functions and their derivatives by the plain symbols of the model."""
    return sp.sympify(expr).xreplace(_forward_map())


@cache
def z_names() -> dict:
    """LaTeX names of the state variables ``z_x, z_theta, ...`` (``z_{x_{1}}``)."""
    from elevib.derivation.model import COORDINATE_NAMES

    return {
        sp.Symbol(f"z_{n}", real=True): f"z_{{{vlatex(sp.Symbol(n))}}}" for n in COORDINATE_NAMES
    }


def latex_of(expr: sp.Basic) -> str:
    """Dot-notation LaTeX of an expression in plain symbols or in time functions."""
    return _latex(sp.sympify(expr))


@cache
def _latex(expr: sp.Basic) -> str:
    """:func:`latex_of`, cached like :func:`mathml_fragment`."""
    return vlatex(expr.xreplace(_back_map()), symbol_names=z_names())


def item(expr: sp.Basic, block: bool = True) -> dict[str, str]:
    """``{"latex", "mathml"}`` of an expression in time functions or plain symbols."""
    return {"latex": latex_of(expr), "mathml": wrap(mathml_fragment(plain(expr)), block)}


#: One piece of a sum: (negative?, LaTeX of its magnitude, MathML of its magnitude).
Piece = tuple[bool, str, str]
#: Widest row of a display (in visible characters, see :func:`_width`) before a sum wraps.
ROW_CHARS = 64
_INVISIBLE = re.compile(r"\\(?:left|right|frac|ddot|dot|mathbf)|[{}_^ ]")
_COMMAND = re.compile(r"\\[A-Za-z]+")


def _width(tex: str) -> int:
    """A rough count of the characters a LaTeX fragment shows (a command such as ``\\theta``
    counts as one; ``\\left``, ``\\frac``, braces and scripts marks as none)."""
    return len(_COMMAND.sub("x", _INVISIBLE.sub("", tex)))


def pieces(expr: sp.Basic) -> list[Piece]:
    """The terms of a sum (one piece for anything else), each with its sign pulled out."""
    expr = sp.sympify(expr)
    terms = expr.as_ordered_terms() if isinstance(expr, sp.Add) else [expr]
    out = []
    for term in terms:
        neg = term.could_extract_minus_sign()
        mag = -term if neg else term
        out.append((neg, latex_of(mag), mathml_fragment(plain(mag))))
    return out


def coefficient_pieces(terms: list[tuple[sp.Expr, sp.Basic]]) -> list[Piece]:
    """Pieces of ``sum(coefficient * variable)`` in the given order; a coefficient that is a sum
    gets parentheses, a unit coefficient is left out."""
    out = []
    for coef, var in terms:
        neg = coef.could_extract_minus_sign()
        mag = -coef if neg else coef
        var_t, var_m = latex_of(var), mathml_fragment(plain(var))
        if mag == 1:
            out.append((neg, var_t, var_m))
            continue
        coef_t, coef_m = latex_of(mag), mathml_fragment(plain(mag))
        if isinstance(mag, sp.Add):
            coef_t = rf"\left({coef_t}\right)"
            coef_m = f"<mrow><mo>(</mo>{coef_m}<mo>)</mo></mrow>"
        out.append(
            (neg, f"{coef_t} {var_t}", f"<mrow>{coef_m}<mo>&InvisibleTimes;</mo>{var_m}</mrow>")
        )
    return out


def _join(chunk: list[Piece], first: bool) -> tuple[str, str]:
    """A run of pieces with their signs ("a - b + c"); ``first``: the run starts the sum."""
    tex, mml = [], []
    for n, (neg, t_, m_) in enumerate(chunk):
        lead = first and n == 0
        tex.append(("-" if lead else " - ") + t_ if neg else ("" if lead else " + ") + t_)
        mml.append(("<mo>-</mo>" if neg else ("" if lead else "<mo>+</mo>")) + m_)
    return "".join(tex), "".join(mml)


def _rows(ps: list[Piece], budget: int) -> list[list[Piece]]:
    """Greedy split of pieces into rows at most ``budget`` characters wide (at least one piece a
    row)."""
    rows: list[list[Piece]] = [[]]
    used = 0
    for p in ps:
        w = _width(p[1]) + 3
        if rows[-1] and used + w > budget:
            rows.append([])
            used = 0
        rows[-1].append(p)
        used += w
    return rows


#: One displayed equation of an aligned block: (left-hand side or None, pieces of the sum,
#: right-hand side or None); sides are (LaTeX, MathML fragment).
Entry = tuple[tuple[str, str] | None, list[Piece], tuple[str, str] | None]


def aligned(entries: list[Entry], budget: int = ROW_CHARS) -> dict[str, str]:
    """Several equations in one display, aligned at "=", each sum wrapped over rows when long.

    A single short equation prints on one line. Otherwise LaTeX uses ``aligned`` and MathML an
    ``mtable`` whose cells are aligned with inline styles (MathML Core has no ``columnalign``).
    """
    grid = []  # (entry, rows of pieces)
    for lhs, ps, rhs in entries:
        grid.append((lhs, _rows(ps or [(False, "0", "<mn>0</mn>")], budget), rhs))
    if len(grid) == 1 and len(grid[0][1]) == 1:
        lhs, (row,), rhs = grid[0]
        t_, m_ = _join(row, True)
        return {
            "latex": (f"{lhs[0]} = " if lhs else "") + t_ + (f" = {rhs[0]}" if rhs else ""),
            "mathml": wrap(
                "<mrow>"
                + (f"{lhs[1]}<mo>=</mo>" if lhs else "")
                + f"<mrow>{m_}</mrow>"
                + (f"<mo>=</mo>{rhs[1]}" if rhs else "")
                + "</mrow>"
            ),
        }
    tex_rows, mml_rows = [], []
    for k, (lhs, rows, rhs) in enumerate(grid):
        for j, row in enumerate(rows):
            top = "0.9em" if k and j == 0 else "0.2em"  # space between equations, not rows
            left = f'<mtd style="text-align: right; padding: {top} 0 0.2em 0">'
            right = f'<mtd style="text-align: left; padding: {top} 0 0.2em 0">'

            t_, m_ = _join(row, j == 0)
            last = j == len(rows) - 1
            tail_t = f" = {rhs[0]}" if rhs and last else ""
            tail_m = f"<mo>=</mo>{rhs[1]}" if rhs and last else ""
            if j == 0:
                tex_rows.append((f"{lhs[0]} &= " if lhs else "& ") + t_ + tail_t)
                cell_l, lead = (lhs[1], "<mo>=</mo>") if lhs else ("", "")
            else:
                tex_rows.append(r"&\quad " + t_ + tail_t)
                cell_l, lead = "", '<mspace width="1em"/>'
            mml_rows.append(
                f"<mtr>{left}{cell_l}</mtd>{right}<mrow>{lead}{m_}{tail_m}</mrow></mtd></mtr>"
            )
    return {
        "latex": "\\begin{aligned}" + " \\\\\n".join(tex_rows) + "\\end{aligned}",
        "mathml": wrap('<mtable displaystyle="true">' + "".join(mml_rows) + "</mtable>"),
    }


def layout(
    ps: list[Piece],
    lhs: tuple[str, str] | None = None,
    rhs: tuple[str, str] | None = None,
    budget: int = ROW_CHARS,
) -> dict[str, str]:
    """``lhs = sum(ps)`` or ``sum(ps) = rhs`` as one display (see :func:`aligned`)."""
    return aligned([(lhs, ps, rhs)], budget)


def equation(lhs: tuple[str, str], expr: sp.Basic, budget: int = ROW_CHARS) -> dict[str, str]:
    """``{"latex", "mathml"}`` of ``lhs = expr``; ``lhs`` is (LaTeX, MathML fragment)."""
    return layout(pieces(expr), lhs=lhs, budget=budget)


def _partial(top: str, q_tex: str, q_mml: str, rate: bool) -> tuple[str, str]:
    """LaTeX and MathML of ``dTop/dq`` or ``dTop/dq_dot`` (partial derivatives)."""
    qt = rf"\dot{{{q_tex}}}" if rate else q_tex
    if rate and "_" in q_tex:  # x_{1} -> \dot{x}_{1}
        base, sub = q_tex.split("_", 1)
        qt = rf"\dot{{{base}}}_{sub}"
    tex = rf"\frac{{\partial {top}}}{{\partial {qt}}}"
    mml = (
        f"<mfrac><mrow><mo>&#x2202;</mo><mi>{top}</mi></mrow>"
        f"<mrow><mo>&#x2202;</mo>{q_mml}</mrow></mfrac>"
    )
    return tex, mml


def _bold(s: str) -> str:
    return f"<mi>{bold_letters(s)}</mi>"


def _block_item(m: sp.Matrix, tex: str, base: str, sub: str) -> dict[str, str]:
    """A block of a matrix, named like ``A_21``."""
    mml = f"<msub>{_bold(base)}<mn>{sub}</mn></msub>"
    return {
        "latex": f"{tex} = {latex_of(m)}",
        "mathml": wrap(f"<mrow>{mml}<mo>=</mo>{mathml_fragment(m)}</mrow>"),
    }


def _matrix_item(m: sp.Matrix, name: str | None = None, transpose: bool = False) -> dict[str, str]:
    """A matrix, with ``name =`` in front when a name is given (``K_u`` prints as K with u);
    ``transpose``: print a column vector as a row with a superscript T."""
    body_t, body_m = latex_of(m.T if transpose else m), mathml_fragment(m.T if transpose else m)
    if transpose:
        body_t, body_m = f"{body_t}^{{T}}", f"<msup>{body_m}<mi>T</mi></msup>"
    if name is None:
        return {"latex": body_t, "mathml": wrap(body_m)}
    base, _, sub = name.partition("_")
    tex = rf"\mathbf{{{base}}}" + (f"_{{{sub}}}" if sub else "")
    mml = _bold(base)
    if sub:
        mml = f"<msub>{mml}<mi>{sub}</mi></msub>"
    return {"latex": f"{tex} = {body_t}", "mathml": wrap(f"<mrow>{mml}<mo>=</mo>{body_m}</mrow>")}
