"""Unicode helpers shared by the MathML writers and the figures (no imports beyond the standard
library)."""

from __future__ import annotations

__all__ = ["GREEK", "bold_letters"]

#: The Greek letters by their LaTeX names, the one table of the MathML converter, the course's
#: prose and the figures' Unicode labels.
GREEK = {
    name: chr(cp)
    for name, cp in (
        ("alpha", 0x3B1),
        ("beta", 0x3B2),
        ("gamma", 0x3B3),
        ("delta", 0x3B4),
        ("epsilon", 0x3B5),
        ("varepsilon", 0x3B5),
        ("zeta", 0x3B6),
        ("eta", 0x3B7),
        ("theta", 0x3B8),
        ("lambda", 0x3BB),
        ("mu", 0x3BC),
        ("nu", 0x3BD),
        ("pi", 0x3C0),
        ("rho", 0x3C1),
        ("sigma", 0x3C3),
        ("tau", 0x3C4),
        ("phi", 0x3C6),
        ("varphi", 0x3C6),
        ("psi", 0x3C8),
        ("xi", 0x3BE),
        ("kappa", 0x3BA),
        ("omega", 0x3C9),
        ("Phi", 0x3A6),
        ("Delta", 0x394),
        ("Omega", 0x3A9),
    )
}


def bold_letters(text: str) -> str:
    """Mathematical bold letters and digits (U+1D400...).

    MathML Core renders ``mathvariant="bold"`` as plain text, but these code points are bold in
    any math font.
    """
    out = []
    for ch in text:
        if "A" <= ch <= "Z":
            out.append(chr(0x1D400 + ord(ch) - ord("A")))
        elif "a" <= ch <= "z":
            out.append(chr(0x1D41A + ord(ch) - ord("a")))
        elif "0" <= ch <= "9":
            out.append(chr(0x1D7CE + ord(ch) - ord("0")))
        else:
            out.append(ch)
    return "".join(out)
