"""The lessons' prose: plain-text subscripts (``f_n``, ``ω_n``, ``v_res``) as math.

The lesson sources write a subscripted symbol in running text as it is typed, ``f_n``; printed
as it stands, the underscore shows in the notebook, the HTML page, the handout and the slides.
:func:`prose_math` turns each such symbol into inline LaTeX math (``$f_n$``,
``$\\omega_n$``, ``$v_\\mathrm{res}$``), which every one of them renders, once, where the
sources are read (:func:`reports.course.build.lesson_sources`).  Code (fenced blocks and
backtick spans), math already written as ``$...$`` and the targets of links and images are
left as they are.

Examples
--------
>>> prose_math("f_n, ω_n = 2π f_n and v_res = 2 L f_sway")  # also 2k_s(l2 - l1)
'$f_n$, $\\\\omega_n$ = 2π $f_n$ and $v_\\\\mathrm{res}$ = 2 L $f_\\\\mathrm{sway}$'
>>> prose_math("keep `gap_min_hz`, $x_0$ and ![a](figures/fbd_cabin.png)")
'keep `gap_min_hz`, $x_0$ and ![a](figures/fbd_cabin.png)'
>>> prose_math("η̈_r + ω_r²η_r = φ_rᵀF")
'$\\\\ddot{\\\\eta}_r$ + $\\\\omega_r^{2}\\\\eta_r$ = $\\\\varphi_r^{\\\\mathrm{T}}$F'
"""

from __future__ import annotations

import re
import unicodedata

from elevib.reports.text.unicode_math import GREEK

__all__ = ["TEX_OF_GREEK", "prose_math"]

#: The Greek letters as LaTeX (``ω`` -> ``\\omega``, ``φ`` -> ``\\varphi``), from the one table the
#: MathML converter reads, so that every letter written here is one it renders.
TEX_OF_GREEK = {letter: "\\" + name for name, letter in GREEK.items()}
#: Superscripts that may follow a subscripted symbol.
SUPERSCRIPTS = {"²": "2", "³": "3", "ᵀ": r"\mathrm{T}"}
#: Combining dots over the symbol's last letter (the text is read decomposed: ẍ is x and its dots).
DOTS = {"\u0307": r"\dot", "\u0308": r"\ddot"}

_LETTERS = "A-Za-z" + "".join(TEX_OF_GREEK)
_SYMBOL = re.compile(
    rf"(?<![A-Za-z_{''.join(TEX_OF_GREEK)}\\.])([{_LETTERS}]+)([\u0307\u0308]?)_([A-Za-z0-9]+)"
    r"(?:([²³ᵀ])|(?![A-Za-z0-9_]|\.(?:png|svg|gif|py|md|csv|json)\b))"
)
# What is left alone: fenced code, code spans, math, link and image targets.
_KEEP = re.compile(r"```.*?```|`(?:[^`\n]|\n(?!\n))*`|\$\$.*?\$\$|\$[^$\n]*\$|\]\([^)\n]*\)", re.S)


def _latex(m: re.Match) -> str:
    name, dot, sub, sup = m.groups()
    head = [TEX_OF_GREEK.get(c, c) for c in name]
    last = head[-1]
    if dot:
        last = f"{DOTS[dot]}{{{last}}}"
    head = "".join(head[:-1]) + last
    sub_tex = sub if len(sub) == 1 or sub.isdigit() else rf"\mathrm{{{sub}}}"
    sup_tex = f"^{{{SUPERSCRIPTS[sup]}}}" if sup else ""
    return f"${head}_{sub_tex}{sup_tex}$"


def _prose(text: str) -> str:
    # Decomposed, a precomposed ẋ or ẍ is its letter and its dots.  Two symbols side by side
    # (ω_r²η_r) make one formula, not "$...$$...$" (a display opener).
    done = _SYMBOL.sub(_latex, unicodedata.normalize("NFD", text)).replace("$$", "")
    return unicodedata.normalize("NFC", done)


def prose_math(text: str) -> str:
    """``text`` with each plain-text subscripted symbol of its prose as inline math."""
    out, at = [], 0
    for m in _KEEP.finditer(text):
        out.append(_prose(text[at : m.start()]))
        out.append(m.group(0))
        at = m.end()
    out.append(_prose(text[at:]))
    return "".join(out)
