"""A small LaTeX -> presentation MathML converter (no JavaScript, no network: the HTML report
shows the MathML that the browser renders natively).

It knows the subset the report uses: letters, numbers, operators, Greek letters, ``\\frac``,
``\\tfrac``, ``\\sqrt``, accents (``\\dot``, ``\\ddot``, ``\\hat``, ``\\bar``), sub- and
superscripts, ``\\mathbf``, ``\\text``/``\\mathrm``, spaces, ``\\left``/``\\right`` and
``bmatrix``; anything else raises :class:`TexError`, so a typo cannot slip into the report.
:func:`elevib.reports.text.render.tex` (the ``tex`` filter) and
:mod:`elevib.reports.text.derivation_doc` (the textbook formulas) both convert through
:func:`tex_to_mathml`.
"""

from __future__ import annotations

import re

from markupsafe import escape

from elevib.reports.text.unicode_math import GREEK, bold_letters

__all__ = ["MATHML_NS", "TexError", "tex_to_mathml"]

MATHML_NS = "http://www.w3.org/1998/Math/MathML"

_OPERATORS = {
    "approx": "\u2248",
    "times": "\u00d7",
    "cdot": "\u22c5",
    "pm": "\u00b1",
    "le": "\u2264",
    "ge": "\u2265",
    "leq": "\u2264",
    "geq": "\u2265",
    "ll": "\u226a",
    "gg": "\u226b",
    "to": "\u2192",
    "partial": "\u2202",
    "sum": "\u2211",
    "int": "\u222b",
    "propto": "\u221d",
    "Rightarrow": "\u21d2",
    "neq": "\u2260",
    "sim": "\u223c",
    "in": "\u2208",
    "lvert": "|",
    "rvert": "|",
    "mp": "\u2213",
    "ldots": "\u2026",
}
_FUNCTIONS = ("sin", "cos", "exp", "ln", "log", "max", "min", "arcsin")
_ACCENTS = {"dot": "\u02d9", "ddot": "\u00a8", "hat": "^", "bar": "\u00af"}
_SPACES = {",": "0.17em", ";": "0.28em", " ": "0.25em", "quad": "1em", "qquad": "2em"}
_TOKEN = re.compile(r"\\[A-Za-z]+|\\.|[A-Za-z]|\d+(?:\.\d+)?|\s+|.")


class TexError(ValueError):
    """A LaTeX construct the small converter does not know."""


def _tokens(tex: str) -> list[str]:
    return [t for t in _TOKEN.findall(tex) if not t.isspace()]


def _raw_group(tex: str, start: int) -> tuple[str, int]:
    """The text of the ``{...}`` group starting at ``tex[start] == "{"`` and the index after it."""
    if tex[start] != "{":
        raise TexError(f"expected '{{' at {start} in {tex!r}")
    depth = 0
    for i in range(start, len(tex)):
        depth += {"{": 1, "}": -1}.get(tex[i], 0)
        if depth == 0:
            return tex[start + 1 : i], i + 1
    raise TexError(f"unbalanced braces in {tex!r}")


def _letters(n: int) -> str:
    """0 -> "a", 25 -> "z", 26 -> "ba": a placeholder suffix that tokenizes as letters."""
    digits = ""
    while True:
        n, r = divmod(n, 26)
        digits = chr(ord("a") + r) + digits
        if n == 0:
            return digits


def _index(letters: str) -> int:
    n = 0
    for ch in letters:
        n = 26 * n + ord(ch) - ord("a")
    return n


class _Tex:
    """Recursive-descent conversion of a LaTeX subset to presentation MathML.

    Grammar: a *sequence* is a list of *scripted* atoms (an atom with optional ``_`` and ``^``
    groups); an *atom* is a token or a ``{...}`` group; a command (``\\frac``, ``\\dot``, ...)
    takes its arguments as groups.  ``\\text{...}``/``\\mathrm{...}`` are cut out before
    tokenizing so that they keep their spaces.  A sum with a subscript is set as ``<munder>``
    (limits below, as in display style); ``\\begin{bmatrix} a & b \\\\ c & d \\end{bmatrix}``
    is an ``<mtable>`` in brackets.
    """

    def __init__(self, tex: str) -> None:
        self.tex = tex
        # \text{...} and \mathrm{...} keep their spaces: cut them out before tokenizing.
        self.texts: list[tuple[str, str]] = []
        out, i = [], 0
        for m in re.finditer(r"\\(text|mathrm)\s*(?=\{)", tex):
            if m.start() < i:
                continue
            body, end = _raw_group(tex, m.end())
            out.append(tex[i : m.start()] + f"\\TEXT{_letters(len(self.texts))} ")
            self.texts.append((m.group(1), body))
            i = end
        out.append(tex[i:])
        self.toks = _tokens("".join(out))
        self.pos = 0

    def peek(self) -> str | None:
        return self.toks[self.pos] if self.pos < len(self.toks) else None

    def take(self) -> str:
        tok = self.toks[self.pos]
        self.pos += 1
        return tok

    def convert(self) -> str:
        body = self.sequence(end=None)
        if self.peek() is not None:
            raise TexError(f"unexpected {self.peek()!r} in {self.tex!r}")
        return body

    def sequence(self, end: str | None) -> str:
        parts = []
        while self.peek() is not None and self.peek() != end:
            parts.append(self.scripted())
        if end is not None:
            if self.peek() != end:
                raise TexError(f"missing {end!r} in {self.tex!r}")
            self.take()
        return parts[0] if len(parts) == 1 else "<mrow>" + "".join(parts) + "</mrow>"

    def group(self) -> str:
        if self.peek() == "{":
            self.take()
            return self.sequence(end="}")
        return self.atom()

    def scripted(self) -> str:
        base = self.atom()
        sub = sup = None
        while self.peek() in ("_", "^"):
            which = self.take()
            if which == "_":
                sub = self.group()
            else:
                sup = self.group()
        if base == f"<mo>{_OPERATORS['sum']}</mo>" and sub is not None and sup is None:
            return f"<munder>{base}{sub}</munder>"
        if sub is not None and sup is not None:
            return f"<msubsup>{base}{sub}{sup}</msubsup>"
        if sub is not None:
            return f"<msub>{base}{sub}</msub>"
        if sup is not None:
            return f"<msup>{base}{sup}</msup>"
        return base

    def atom(self) -> str:
        tok = self.take()
        if tok == "{":
            return self.sequence(end="}")
        if tok.startswith("\\"):
            return self.command(tok[1:])
        if tok.isalpha():
            return f"<mi>{escape(tok)}</mi>"
        if tok[0].isdigit():
            return f"<mn>{tok}</mn>"
        return f"<mo>{escape(tok) if tok != '-' else chr(0x2212)}</mo>"

    def command(self, name: str) -> str:
        if name.startswith("TEXT"):
            kind, body = self.texts[_index(name[4:])]
            text = escape(body).replace(" ", "\u00a0")
            if kind == "mathrm":
                return f'<mi mathvariant="normal">{text}</mi>'
            return f"<mtext>{text}</mtext>"
        if name in GREEK:
            return f"<mi>{GREEK[name]}</mi>"
        if name in _OPERATORS:
            return f"<mo>{_OPERATORS[name]}</mo>"
        if name in _FUNCTIONS:
            return f"<mi>{name}</mi><mo>\u2061</mo>"
        if name in _SPACES:
            return f'<mspace width="{_SPACES[name]}"/>'
        if name in ("left", "right"):
            return self.atom()
        if name in ("{", "}", "%", "&", "#"):
            return f"<mo>{escape(name)}</mo>"
        if name == "infty":
            return "<mi>\u221e</mi>"
        if name in _ACCENTS:
            return f'<mover accent="true">{self.group()}<mo>{_ACCENTS[name]}</mo></mover>'
        if name == "frac":
            a = self.group()
            return f"<mfrac>{a}{self.group()}</mfrac>"
        if name == "tfrac":
            a = self.group()
            return f'<mstyle displaystyle="false"><mfrac>{a}{self.group()}</mfrac></mstyle>'
        if name == "sqrt":
            return f"<msqrt>{self.group()}</msqrt>"
        if name == "mathbf":
            return re.sub(
                r"<m[in]>([^<]*)</m[in]>",
                lambda m: f"<mi>{bold_letters(m.group(1))}</mi>",
                self.group(),
            )
        if name == "begin":
            return self.matrix()
        raise TexError(f"unknown LaTeX command \\{name} in {self.tex!r}")

    def _environment_name(self) -> str:
        if self.take() != "{":
            raise TexError(f"expected an environment name in {self.tex!r}")
        letters = []
        while self.peek() not in ("}", None):
            letters.append(self.take())
        if self.peek() is None:
            raise TexError(f"unbalanced braces in {self.tex!r}")
        self.take()
        return "".join(letters)

    def matrix(self) -> str:
        """``\\begin{bmatrix} ... \\end{bmatrix}``: cells split by ``&``, rows by ``\\\\``."""
        name = self._environment_name()
        if name != "bmatrix":
            raise TexError(f"unknown environment {name!r} in {self.tex!r}")
        rows: list[list[str]] = []
        cells: list[str] = []
        parts: list[str] = []
        while True:
            tok = self.peek()
            if tok is None:
                raise TexError(f"missing \\end{{bmatrix}} in {self.tex!r}")
            if tok in ("&", "\\\\", "\\end"):
                self.take()
                cells.append(parts[0] if len(parts) == 1 else "<mrow>" + "".join(parts) + "</mrow>")
                parts = []
                if tok != "&":
                    rows.append(cells)
                    cells = []
                if tok == "\\end":
                    self._environment_name()
                    break
            else:
                parts.append(self.scripted())
        body = "".join("<mtr>" + "".join(f"<mtd>{c}</mtd>" for c in r) + "</mtr>" for r in rows)
        return f"<mrow><mo>[</mo><mtable>{body}</mtable><mo>]</mo></mrow>"


def tex_to_mathml(latex: str, block: bool = False) -> str:
    r"""Convert a LaTeX string (the subset of :class:`_Tex`) to a ``<math>`` element.

    Parameters
    ----------
    latex : str
        The formula, without ``$`` delimiters.
    block : bool
        Display (``display="block"``) instead of inline math.

    Raises
    ------
    TexError
        For a construct outside the subset (an unknown command or environment, unbalanced
        braces).

    Examples
    --------
    >>> tex_to_mathml(r"v^2")
    '<math xmlns="http://www.w3.org/1998/Math/MathML"><msup><mi>v</mi><mn>2</mn></msup></math>'
    >>> tex_to_mathml(r"\begin{bmatrix} a & b \\ c & d \end{bmatrix}").count("<mtd>")
    4
    """
    display = ' display="block"' if block else ""
    return f'<math xmlns="{MATHML_NS}"{display}>{_Tex(str(latex)).convert()}</math>'
