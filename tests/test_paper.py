"""The transcription is faithful: raw text verbatim, machine strings equal the LaTeX, typos kept."""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest
import sympy as sp

from elevib.derivation import paper

# The extracted text lies in shared/paper/ beside the repository (ELEVIB_PAPER_TEXT overrides it).
PAPER_TEXT = Path(
    os.environ.get(
        "ELEVIB_PAPER_TEXT",
        Path(__file__).resolve().parents[2]
        / "shared"
        / "paper"
        / "song-2023-jmst-elevator-horizontal-vibration.txt",
    )
)


@pytest.fixture(scope="module")
def text() -> str:
    if not PAPER_TEXT.exists():
        pytest.skip("the extracted paper text is not available")
    return PAPER_TEXT.read_text(encoding="utf-8")


def _norm(s: str) -> str:
    return re.sub(r"\s+", " ", s).strip()


# --------------------------------------------------------------------------------------------------
# raw text is verbatim
# --------------------------------------------------------------------------------------------------


def test_eq1_block_and_lines_are_verbatim(text):
    assert paper.EQ1_LATEX_BLOCK in text
    for line in paper.EQ1_LINES:
        assert line.latex in text
    assert [ln.number for ln in paper.EQ1_LINES] == list(range(1, 9))


def test_formulas_are_verbatim(text):
    latex = [paper.EQ2_LATEX, paper.EQ2_MATRICES_LATEX, paper.EQ4.latex, paper.OMEGA.latex]
    latex += [paper.M0_FORMULA.latex]
    for exc in paper.EXCITATIONS:
        latex += [exc.latex, exc.period.latex]
        latex += [pc.latex for pc in exc.pieces]
    latex += [f.latex for f in paper.CONTACT_FORMULAS.values()]
    missing = [s for s in latex if s not in text]
    assert missing == []


def test_printed_numbers_are_verbatim(text):
    flat = _norm(text)
    quantities = [
        *paper.TABLE1.values(),
        *paper.SEC2.values(),
        *paper.SEC23.values(),
        *paper.SEC24.values(),
        *paper.SEC31.values(),
    ]
    quantities += [v for c in paper.CLAIMS for v in c.values]
    missing = [q.printed for q in quantities if _norm(q.printed) not in flat]
    assert missing == []
    # the number itself is in its printed text
    words = {"zero": 0.0, "twice": 2.0, "three": 3.0}
    for qty in quantities:
        numbers = [float(x) for x in re.findall(r"\d+(?:\.\d+)?", qty.printed)]
        numbers += [n / 100 for n in numbers] if "%" in qty.printed else []
        numbers += [
            float(a) * 10 ** int(b)
            for a, b in re.findall(r"(\d+(?:\.\d+)?) \\times 10\^(\d+)", qty.printed)
        ]
        numbers += [v for w, v in words.items() if w in qty.printed.split()]
        assert qty.value in numbers, qty


def test_claim_quotes_are_verbatim(text):
    flat = _norm(text)
    for claim in paper.CLAIMS:
        for fragment in claim.quote.split(" ... "):
            assert _norm(fragment) in flat, (claim.id, fragment)


# --------------------------------------------------------------------------------------------------
# machine-readable strings equal the LaTeX (nothing filled in)
# --------------------------------------------------------------------------------------------------


def _latex_to_sympy(latex: str) -> str:
    """Translate an Eq. (1) line with the token map of the transcription, nothing else."""
    s = latex.replace(" = 0", "")
    s = s.replace(r"\left[", "(").replace(r"\right]", ")")
    for tok, name in sorted(paper.EQ1_TOKENS, key=lambda tn: -len(tn[0])):
        s = s.replace(tok, f" {name} ")
    # drop closing brackets without an opener (line 6 prints one)
    out, depth = [], 0
    for ch in s:
        if ch == "(":
            depth += 1
        elif ch == ")":
            if depth == 0:
                continue
            depth -= 1
        out.append(ch)
    s = "".join(out)
    # juxtaposition is multiplication
    tokens = re.findall(r"[A-Za-z_][A-Za-z_0-9]*|\d+|[()+\-]", s)
    res: list[str] = []
    for tok in tokens:
        if res and (res[-1] not in "(+-") and tok not in ")+-":
            res.append("*")
        res.append(tok)
    return " ".join(res)


@pytest.mark.parametrize("line", paper.EQ1_LINES, ids=lambda ln: f"line{ln.number}")
def test_eq1_expr_equals_its_latex(line):
    from_latex = sp.parse_expr(_latex_to_sympy(line.latex))
    stored = sp.parse_expr(line.expr)
    assert sp.expand(from_latex - stored) == 0


def test_eq1_typos_are_kept():
    lines = {ln.number: ln for ln in paper.EQ1_LINES}
    for k in (1, 2, 3, 4, 5, 6):
        assert lines[k].expr.startswith("m0*x")  # m0 where m1 (1-5) and x4 where x (6)
    assert "m1" not in " ".join(ln.expr for ln in paper.EQ1_LINES)
    assert lines[6].expr.startswith("m0*x4_ddot")
    assert lines[4].expr == lines[5].expr and lines[4].latex == lines[5].latex
    assert lines[8].expr.endswith("- x4_dot))")  # x4_dot where x3_dot is expected
    assert lines[7].expr.startswith("J*theta_ddot + l2*(") and lines[8].expr.startswith(
        "J*theta_ddot + l2*("
    )
    assert sum(ln.expr.count("l_l") for ln in paper.EQ1_LINES) == 12
    assert " l1" not in " ".join(ln.expr for ln in paper.EQ1_LINES)
    (reading,) = paper.EQ1_READINGS
    assert (reading.printed, reading.read_as) == ("l_l", "l1")
    assert reading.origin == "extraction artifact"


def test_eq2_as_printed():
    eq2 = paper.EQ2
    assert eq2.P == ("x", "theta", "x1", "x2", "x3", "x4")
    assert eq2.M_diag == ("m0", "J") + ("m1",) * 6  # 8 entries for 6 DOF
    assert len(eq2.R_tokens_latex) == len(eq2.R_tokens) == 32
    assert eq2.R_tokens_latex[-1] == "c_2l" and eq2.R_tokens[-1] == paper.ILLEGIBLE
    legible = [(i, j) for i in range(6) for j in range(6) if eq2.R[i][j] != paper.ILLEGIBLE]
    assert legible == [(0, j) for j in range(paper.R_PLACED_IN_ROW_1)] == [(0, j) for j in range(5)]
    assert eq2.R[0][:5] == ("4*c2", "2*c2*(l2 - l1)", "-c2", "-c2", "-c2")
    for tok_latex, tok in zip(eq2.R_tokens_latex[:-1], eq2.R_tokens[:-1], strict=True):
        plain = re.sub(r"(\d)([a-z])", r"\1*\2", tok_latex.replace("_", ""))
        plain = plain.replace("2l", "2*l").replace("2(", "2*(")
        assert sp.parse_expr(tok) == sp.parse_expr(plain)
    assert eq2.K == eq2.Q == paper.MISSING


def test_excitation_typos_are_kept():
    eq6 = paper.EQ6
    assert eq6.pieces[0].rhs == "2*H/T*t - 2*A*n"
    assert eq6.pieces[0].upper == "n*T + T_b/2"
    assert eq6.pieces[1].lower == "n*T_b + 2"
    assert eq6.pieces[2].rhs == "u_2(t + t_0)"
    assert eq6.period.rhs == "4*Delta_l/v_o"
    assert paper.EQ7.pieces[0].upper == "n*T + T_c/2"
    assert paper.EQ8.pieces[2].lhs_has_argument is False
    assert paper.EQ5.pieces[1].lower_closed is False  # t in (0, +oo)
    kinds = {(r.kind, r.printed) for r in eq6.readings}
    assert {("symbol", "T"), ("symbol", "A"), ("bound", "n*T_b + 2"), ("function", "u_2")} <= kinds


def test_si_conversion_once():
    assert paper.TABLE1["k1"].si == pytest.approx(4.0e5)
    assert paper.TABLE1["k2"].si == pytest.approx(1.5e5)
    assert paper.SEC24["Ix"].si == pytest.approx(1.08e-6)
    assert paper.SEC24["E1"].si == pytest.approx(2.0e7)
    assert paper.SEC24["r0"].si == pytest.approx(0.08)
    assert paper.SEC24["wy"].si_unit == "m"
    assert paper.CLAIMS_BY_ID["S34-spacing-phase"].value("phase_min").si == pytest.approx(
        1.3 * 3.141592653589793
    )


def test_claim_records():
    ids = [c.id for c in paper.CLAIMS]
    assert len(ids) == len(set(ids))
    for c in paper.CLAIMS:
        assert c.section.startswith(("Sec. 2.4", "Sec. 3.")), c.id
        assert isinstance(c.needs_simulation, bool)
        assert c.kind in {"result", "trend", "mapping", "input", "reference"}
    lim = paper.CLAIMS_BY_ID["S32-limit-amplitudes"]
    assert [q.value for q in lim.values[:4]] == [2.03, 2.71, 1.28, 1.92]
    assert lim.needs_simulation and lim.figure == "Fig. 10"
    exp = paper.CLAIMS_BY_ID["S35-experiment-stiffness"]
    assert {q.unit for q in exp.values} == {"N/m"}  # printed units typo kept
    for cid in ("S33-frequency-range", "S34-load-mass", "S34-spacing-phase", "S24-deflections"):
        assert not paper.CLAIMS_BY_ID[cid].needs_simulation
    for cid in ("S31-symmetric-zero", "S31-parallel-twice", "S33-reaches-limit", "S35-trend"):
        assert paper.CLAIMS_BY_ID[cid].needs_simulation
