"""Audit of the paper's printed equations and numbers against the derivation and against itself.

Two tables:

* :func:`equation_audit` -- Eq. (1) line by line and term by term, Eq. (2) entry by entry, and the
  matrices that the printed Eq. (1) implies, each against the derived model
  (:func:`derivation.equations.linear_equations` / :func:`~derivation.equations.linear_matrices`).
* :func:`claims_audit` -- every equation and number of the paper that its own inputs determine,
  recomputed (Eqs. (4)-(16), Table 1, Secs. 3.1-3.5), and the claims that need a simulation,
  listed as such.

Both take the transcription (:class:`derivation.paper.Transcription`) as an argument, so that a
corrupted copy can be audited.  Nothing in this module types a paper value: they all come from
:mod:`derivation.paper`.

``python -m elevib.derivation.audit`` writes ``build/tables/audit_equations.csv`` and
``build/tables/audit_claims.csv``.

How an Eq. (1) line is audited
------------------------------
1. The line's transcription is parsed with the plain symbols of :mod:`derivation.model`; the
   declared readings of :data:`derivation.paper.EQ1_READINGS` (``l_l -> l1``) are applied.
2. The line is written as a sum of *terms* ``n * p * v``: ``v`` a variable of the basis
   ``{P'', P', P, u, u'}``, ``p`` a product of parameters, ``n`` a number.
3. It is assigned to the derived row with the fewest differing terms: the fewest variables whose
   coefficients differ, then the fewest differing terms; ties go to the earlier row of ``P``.
   A line that repeats an earlier line is a ``duplicated line``; a derived row without a line is a
   ``missing line``.  When several lines are assigned to one row (the theta equation is printed on
   two lines), the closest line is audited against the full row, each further line against what the
   closer ones leave out (plus the inertia term they share), and their *combined reading*
   (their sum, the shared inertia term counted once) is reported too.
4. The differences are classified, in this order: a common factor shared by two or more
   coefficients (``wrong coefficient``, ``wrong sign`` or ``wrong symbol``); then term by term a
   number of the wrong sign (``wrong sign``) or size (``wrong coefficient``); an extra and a missing
   term of the same variable that differ by one symbol (``wrong symbol``, e.g. ``m0`` for ``m1``);
   an extra and a missing term of two variables of the same kind with equal coefficients
   (``wrong index``, e.g. ``x4_dot`` for ``x3_dot``; after a common factor is corrected); what is
   left is ``extra term(s)`` / ``missing term(s)``.  The findings of a line add up exactly to
   ``printed - derived`` (checked).
"""

from __future__ import annotations

import math
import os
import re
import sys
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
import sympy as sp
from sympy.core.function import AppliedUndef

from elevib.derivation import paper as _paper
from elevib.derivation import verdicts
from elevib.derivation.equations import LinearModel, linear_equations, linear_matrices
from elevib.derivation.model import COORDINATE_NAMES, PARAMETERS, q, qd, qdd, u, ud

# --------------------------------------------------------------------------------------------------
# Vocabulary and columns
# --------------------------------------------------------------------------------------------------

#: Verdicts of :func:`equation_audit`.
EQUATION_VERDICTS: tuple[str, ...] = (
    "agrees",
    "wrong coefficient",
    "wrong sign",
    "wrong symbol",
    "wrong index",
    "duplicated line",
    "missing line",
    "missing term(s)",
    "extra term(s)",
    "wrong dimension",
    "illegible",
    "missing in text",
)

#: Verdicts of :func:`claims_audit`: those of the one rule set, :mod:`elevib.derivation.verdicts`.
CLAIM_VERDICTS: tuple[str, ...] = (
    "agrees",  # our recomputation reproduces the printed value (within 5 %, 10 % for "about")
    "close",  # within 15 %
    "differs",  # our recomputation from the paper's own inputs gives another value
    "consistent",  # two statements of the paper agree with each other
    "inconsistent",  # two statements of the paper contradict each other
    "not determined",  # the paper's own inputs do not determine it (needs a simulation, data, ...)
    "computed",  # the paper prints a formula but no number; ours is given for reference
)
assert set(CLAIM_VERDICTS) <= set(verdicts.VERDICTS)

#: Columns of :func:`equation_audit`.
EQUATION_COLUMNS: dict[str, str] = {
    "id": "stable identifier of the finding",
    "group": "what is audited: 'Eq. (1)', 'Eq. (2)' or 'implied by Eq. (1)'",
    "item": "the line, term or matrix entry",
    "line": "printed line(s) of Eq. (1) involved ('' if none)",
    "row": "derived equation (row of P) the item belongs to ('' if none)",
    "printed": "the printed item in SymPy syntax: a line as transcribed (printed symbols), a term "
    "or entry after the declared readings",
    "derived": "the correct item from the derivation",
    "verdict": "one of EQUATION_VERDICTS; a line lists the verdicts of its terms, '; '-joined",
    "explanation": "why",
}

#: Columns of :func:`claims_audit`.
CLAIM_COLUMNS: dict[str, str] = {
    "id": "stable identifier of the check",
    "source": "equation, table or section of the paper",
    "claim": "id of the claim record in derivation.paper.CLAIMS ('' if none)",
    "quantity": "what is compared",
    "printed": "the printed value or formula, as printed",
    "paper": "the printed value in SI units (NaN if the paper prints no number)",
    "ours": "our value in SI units, recomputed from the paper's own inputs (NaN if none)",
    "ratio": "ours / paper (NaN if either is missing or the paper's value is zero), as in the "
    "report's headline table",
    "unit": "SI unit of paper and ours",
    "verdict": "one of CLAIM_VERDICTS",
    "explanation": "how ours is obtained and what the comparison shows",
    "needs_simulation": "True if only a simulation can check the claim (compared by the report)",
}

#: Relative tolerance for a value the paper calls "about".
ABOUT = verdicts.ABOUT

#: The plain-symbol basis of an equation, in the order P'', P', P, u, u'.
BASIS: tuple[sp.Symbol, ...] = (*qdd, *qd, *q, *u, *ud)
_ORDER = {v: i for i, v in enumerate(BASIS)}
_KIND = {
    **{v: "inertia" for v in qdd},
    **{v: "damping" for v in qd},
    **{v: "stiffness" for v in q},
    **{v: "rail input" for v in u},
    **{v: "rail input rate" for v in ud},
}

#: The printed, garbled symbol of Eq. (1) (``l_{l}``), kept as its own symbol.
L_L = sp.Symbol("l_l", positive=True)

Term = tuple[sp.Symbol, sp.Expr]


# --------------------------------------------------------------------------------------------------
# Terms and their classification
# --------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Finding:
    """One classified difference between a printed and a derived linear form.

    ``printed - derived`` of all findings of a comparison add up to the printed minus the derived
    expression.
    """

    verdict: str
    printed: sp.Expr
    derived: sp.Expr
    variables: tuple[sp.Symbol, ...]
    explanation: str


def _namespace() -> dict[str, sp.Symbol]:
    ns = {str(s): s for s in (*PARAMETERS, *BASIS)}
    ns["l_l"] = L_L
    return ns


_NS = _namespace()


def parse_eq1(text: str, readings: Iterable[_paper.Reading] = ()) -> sp.Expr:
    """Parse a transcribed Eq. (1) line with the plain symbols of :mod:`derivation.model`.

    Parameters
    ----------
    text : str
        SymPy string of the printed left-hand side.
    readings : iterable of Reading
        Declared readings; those of kind ``"symbol"`` are substituted.

    Returns
    -------
    sympy.Expr
        The expanded expression.
    """
    expr = sp.parse_expr(text, local_dict=dict(_NS))
    subs = {}
    for r in readings:
        if r.kind == "symbol":
            subs[_NS.get(r.printed, sp.Symbol(r.printed))] = _NS.get(
                r.read_as, sp.Symbol(r.read_as)
            )
    return sp.expand(expr.xreplace(subs))


def terms(expr: sp.Expr) -> dict[Term, sp.Number]:
    """Split a linear form into terms ``{(variable, parameter monomial): number}``.

    Raises
    ------
    ValueError
        If a term is not linear in exactly one basis variable.
    """
    out: dict[Term, sp.Number] = {}
    for mono, n in sp.expand(expr).as_coefficients_dict().items():
        if n == 0:
            continue
        powers = mono.as_powers_dict()
        vs = [v for v in powers if v in _ORDER]
        if len(vs) != 1 or powers[vs[0]] != 1:
            raise ValueError(f"term {n * mono} is not linear in one variable of the basis")
        v = vs[0]
        key = (v, mono / v)
        out[key] = out.get(key, 0) + n
    return {k: n for k, n in out.items() if n != 0}


def _by_var(t: dict[Term, sp.Number]) -> dict[sp.Symbol, dict[sp.Expr, sp.Number]]:
    out: dict[sp.Symbol, dict[sp.Expr, sp.Number]] = {}
    for (v, pm), n in t.items():
        out.setdefault(v, {})[pm] = n
    return out


def _coef(d: dict[sp.Expr, sp.Number] | None) -> sp.Expr:
    return sp.Add(*(n * pm for pm, n in (d or {}).items()))


def _form(items: Iterable[tuple[sp.Symbol, sp.Expr, sp.Number]]) -> sp.Expr:
    return sp.Add(*(n * pm * v for v, pm, n in items))


def distance(printed: sp.Expr, derived: sp.Expr) -> tuple[int, int]:
    """``(variables whose coefficients differ, terms that differ)`` between two linear forms."""
    P, T = terms(printed), terms(derived)
    Pv, Tv = _by_var(P), _by_var(T)
    n_vars = sum(Pv.get(v) != Tv.get(v) for v in set(Pv) | set(Tv))
    n_terms = sum(P.get(k) != T.get(k) for k in set(P) | set(T))
    return n_vars, n_terms


def _symbols_of(*exprs: sp.Expr) -> list[sp.Symbol]:
    syms: set[sp.Symbol] = set()
    for e in exprs:
        syms |= {s for s in e.free_symbols if s not in _ORDER}
    return sorted(syms, key=str)


def _swap(
    a: sp.Expr, b: sp.Expr, symbols: Sequence[sp.Symbol]
) -> tuple[sp.Symbol, sp.Symbol] | None:
    """A single symbol replacement ``s -> s2`` that turns ``a`` into ``b``, if there is one."""
    for s in symbols:
        if not a.has(s):
            continue
        for s2 in symbols:
            if s2 != s and sp.expand(a.xreplace({s: s2}) - b) == 0:
                return s, s2
    return None


def _names(vs: Iterable[sp.Symbol]) -> str:
    return ", ".join(str(v) for v in vs)


def classify(printed: sp.Expr, derived: sp.Expr) -> list[Finding]:
    """Classify the differences between a printed and a derived linear form.

    Parameters
    ----------
    printed, derived : sympy.Expr
        Linear forms in :data:`BASIS`.

    Returns
    -------
    list of Finding
        Empty if the two agree.  See the module docstring for the order of the rules.
    """
    P, T = terms(printed), terms(derived)
    Pv, Tv = _by_var(P), _by_var(T)
    allvars = sorted(set(Pv) | set(Tv), key=_ORDER.__getitem__)
    diff = [v for v in allvars if Pv.get(v) != Tv.get(v)]
    symbols = _symbols_of(printed, derived)
    findings: list[Finding] = []

    # 1. a common factor: two or more variables whose coefficients share no term but one ratio
    groups: dict[sp.Expr, list[sp.Symbol]] = {}
    for v in diff:
        if Pv.get(v) and Tv.get(v) and not (Pv[v].keys() & Tv[v].keys()):
            r = sp.cancel(_coef(Pv[v]) / _coef(Tv[v]))
            groups.setdefault(r, []).append(v)
    scale: sp.Expr = sp.S.One
    grouped: set[sp.Symbol] = set()
    if groups:
        r, vs = max(groups.items(), key=lambda kv: (len(kv[1]), -_ORDER[kv[1][0]]))
        if len(vs) >= 2:
            scale, grouped = r, set(vs)
            pc = [_coef(Pv[v]) for v in vs]
            dc = [_coef(Tv[v]) for v in vs]
            pr = sp.Add(*(c * v for c, v in zip(pc, vs, strict=True)))
            dr = sp.Add(*(c * v for c, v in zip(dc, vs, strict=True)))
            if r == -1:
                verdict, why = "wrong sign", f"the terms in {_names(vs)} all have the wrong sign"
            else:
                sw = next(
                    (
                        (s, s2)
                        for s in symbols
                        for s2 in symbols
                        if s != s2
                        and all(
                            sp.expand(a.xreplace({s: s2}) - b) == 0
                            for a, b in zip(pc, dc, strict=True)
                        )
                    ),
                    None,
                )
                if sw is not None:
                    verdict = "wrong symbol"
                    why = f"{sw[0]} printed where {sw[1]} belongs in the terms in {_names(vs)}"
                else:
                    gp = sp.gcd_list(pc)
                    verdict = "wrong coefficient"
                    why = (
                        f"the terms in {_names(vs)} are the derived ones times {sp.sstr(r)}: a "
                        f"common multiplier {sp.sstr(gp)} printed where "
                        f"{sp.sstr(sp.cancel(gp / r))} belongs"
                    )
            findings.append(Finding(verdict, pr, dr, tuple(vs), why))

    # 2. term by term
    extras: list[tuple[sp.Symbol, sp.Expr, sp.Number]] = []
    missing: list[tuple[sp.Symbol, sp.Expr, sp.Number]] = []
    for v in diff:
        if v in grouped:
            continue
        pv, tv = Pv.get(v, {}), Tv.get(v, {})
        for pm in sorted(set(pv) | set(tv), key=sp.default_sort_key):
            n_p, n_t = pv.get(pm, 0), tv.get(pm, 0)
            if n_p == n_t:
                continue
            if n_p and n_t:
                if n_p == -n_t:
                    verdict, why = "wrong sign", f"{sp.sstr(pm * v)} has the wrong sign"
                else:
                    verdict = "wrong coefficient"
                    why = f"{sp.sstr(pm * v)} is printed {n_p} times where the derivation has {n_t}"
                findings.append(Finding(verdict, n_p * pm * v, n_t * pm * v, (v,), why))
            elif n_p:
                extras.append((v, pm, n_p))
            else:
                missing.append((v, pm, n_t))

    # 3. an extra and a missing term of the same variable, one symbol apart: wrong symbol
    for e in list(extras):
        for m in missing:
            if e[0] == m[0] and e[2] == m[2]:
                sw = _swap(e[1], m[1], symbols)
                if sw is not None:
                    findings.append(
                        Finding(
                            "wrong symbol",
                            _form([e]),
                            _form([m]),
                            (e[0],),
                            f"{sw[0]} printed where {sw[1]} belongs ({_KIND[e[0]]} term of {e[0]})",
                        )
                    )
                    extras.remove(e)
                    missing.remove(m)
                    break

    # 4. an extra and a missing term of two variables of one kind, equal coefficients: wrong index
    for e in list(extras):
        for m in missing:
            if e[0] == m[0] or _KIND[e[0]] != _KIND[m[0]]:
                continue
            for s in (sp.S.One, scale) if scale != 1 else (sp.S.One,):
                if sp.expand(e[2] * e[1] / s - m[2] * m[1]) == 0:
                    why = f"{e[0]} printed where {m[0]} belongs ({_KIND[e[0]]} term)"
                    if s != 1:
                        why += f"; the coefficient matches once the common factor {s} is removed"
                    if _KIND[e[0]] == "inertia":
                        why = "wrong inertia term: " + why
                    findings.append(
                        Finding("wrong index", _form([e]), _form([m]), (e[0], m[0]), why)
                    )
                    break
            else:
                continue
            extras.remove(e)
            missing.remove(m)
            break

    # 5. the rest
    if extras:
        vs = tuple(dict.fromkeys(v for v, _, _ in extras))
        findings.append(
            Finding(
                "extra term(s)",
                _form(extras),
                sp.S.Zero,
                vs,
                f"{len(extras)} printed term(s) in {_names(vs)} that the derivation does not have",
            )
        )
    if missing:
        vs = tuple(dict.fromkeys(v for v, _, _ in missing))
        findings.append(
            Finding(
                "missing term(s)",
                sp.S.Zero,
                _form(missing),
                vs,
                f"{len(missing)} derived term(s) in {_names(vs)} that the printed line lacks",
            )
        )

    total = sp.Add(*(f.printed - f.derived for f in findings))
    if sp.expand(total - (printed - derived)) != 0:  # pragma: no cover - internal consistency
        raise AssertionError("findings do not add up to printed - derived")
    return findings


def verdict_of(findings: Sequence[Finding]) -> str:
    """``'agrees'`` or the distinct verdicts of ``findings``, ``'; '``-joined, in order."""
    if not findings:
        return "agrees"
    return "; ".join(dict.fromkeys(f.verdict for f in findings))


def classify_entry(printed: sp.Expr, derived: sp.Expr) -> str:
    """Verdict for one matrix entry."""
    printed, derived = sp.expand(printed), sp.expand(derived)
    if printed == derived:
        return "agrees"
    if derived == 0:
        return "extra term(s)"
    if printed == 0:
        return "missing term(s)"
    if sp.expand(printed + derived) == 0:
        return "wrong sign"
    if _swap(printed, derived, _symbols_of(printed, derived)) is not None:
        return "wrong symbol"
    return "wrong coefficient"


# --------------------------------------------------------------------------------------------------
# Eq. (1): assignment, split rows, combined reading
# --------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class LineAudit:
    """The audit of one printed line of Eq. (1)."""

    number: int
    expr: sp.Expr
    row: int | None  # derived row index, None for a duplicated line
    target: sp.Expr | None
    findings: tuple[Finding, ...]
    duplicate_of: int | None = None
    distance: tuple[int, int] | None = None


@dataclass(frozen=True)
class Eq1Audit:
    """Everything the audit of Eq. (1) finds."""

    lines: tuple[LineAudit, ...]
    combined: dict[int, tuple[tuple[int, ...], sp.Expr, tuple[Finding, ...]]]
    implied: tuple[sp.Expr | None, ...]  # per derived row: the printed equation it implies
    missing_rows: tuple[int, ...]


def audit_eq1(
    transcription: _paper.Transcription | None = None,
    derived: Sequence[sp.Expr] | None = None,
) -> Eq1Audit:
    """Assign every printed line of Eq. (1) to a derived row and classify the differences.

    Parameters
    ----------
    transcription : Transcription, optional
        Defaults to :data:`derivation.paper.PAPER`.
    derived : sequence of sympy.Expr, optional
        The derived linear equations in the row order of P; defaults to
        :func:`derivation.equations.linear_equations`.
    """
    tr = transcription or _paper.PAPER
    rows = tuple(derived if derived is not None else linear_equations())
    exprs = [(ln.number, parse_eq1(ln.expr, tr.eq1_readings)) for ln in tr.eq1_lines]

    audits: dict[int, LineAudit] = {}
    assigned: dict[int, list[tuple[tuple[int, int], int, sp.Expr]]] = {}
    seen: list[tuple[int, sp.Expr]] = []
    for number, e in exprs:
        dup = next((k for k, f in seen if sp.expand(e - f) == 0), None)
        seen.append((number, e))
        if dup is not None:
            audits[number] = LineAudit(number, e, None, None, (), duplicate_of=dup)
            continue
        dists = [distance(e, r) for r in rows]
        best = min(range(len(rows)), key=lambda i: (dists[i], i))
        assigned.setdefault(best, []).append((dists[best], number, e))

    combined: dict[int, tuple[tuple[int, ...], sp.Expr, tuple[Finding, ...]]] = {}
    implied: list[sp.Expr | None] = [None] * len(rows)
    for i, group in sorted(assigned.items()):
        group.sort(key=lambda g: (g[0], g[1]))
        T = rows[i]
        d0, n0, e0 = group[0]
        f0 = tuple(classify(e0, T))
        audits[n0] = LineAudit(n0, e0, i, T, f0, distance=d0)
        implied[i] = e0
        if len(group) == 1:
            continue
        # further lines of the same row: audited against what the closer lines leave out
        left = sp.Add(*(f.derived for f in f0 if f.verdict == "missing term(s)"))
        comb_findings = [f for f in f0 if f.verdict != "missing term(s)"]
        comb = e0
        numbers = [n0]
        for d, n, e in group[1:]:
            shared = sp.Add(*(c * v for v in qdd if (c := e.coeff(v)) != 0 and c == comb.coeff(v)))
            target = sp.expand(
                left + sp.Add(*(T.coeff(v) * v for v in qdd if shared.coeff(v) != 0))
            )
            fn = tuple(classify(e, target))
            audits[n] = LineAudit(n, e, i, target, fn, distance=d)
            comb = sp.expand(comb + e - shared)
            numbers.append(n)
            comb_findings += [f for f in fn if f.verdict != "missing term(s)"]
            left = sp.Add(*(f.derived for f in fn if f.verdict == "missing term(s)"))
        comb_findings += (
            [
                Finding(
                    "missing term(s)",
                    sp.S.Zero,
                    left,
                    tuple(v for v in BASIS if left.has(v)),
                    "derived terms that none of the lines supplies",
                )
            ]
            if left != 0
            else []
        )
        total = sp.Add(*(f.printed - f.derived for f in comb_findings))
        if sp.expand(total - (comb - T)) != 0:
            comb_findings = classify(comb, T)
        combined[i] = (tuple(numbers), comb, tuple(comb_findings))
        implied[i] = comb

    missing_rows = tuple(i for i in range(len(rows)) if i not in assigned)
    ordered = tuple(audits[n] for n, _ in exprs)
    return Eq1Audit(ordered, combined, tuple(implied), missing_rows)


# --------------------------------------------------------------------------------------------------
# The equation table
# --------------------------------------------------------------------------------------------------


def _s(e: object) -> str:
    return sp.sstr(e) if isinstance(e, sp.Basic) else str(e)


def _row_name(i: int | None) -> str:
    return "" if i is None else COORDINATE_NAMES[i]


def _eq_record(
    id_: str,
    group: str,
    item: str,
    line: str,
    row: str,
    printed: object,
    derived: object,
    verdict: str,
    explanation: str,
) -> dict[str, str]:
    return {
        "id": id_,
        "group": group,
        "item": item,
        "line": line,
        "row": row,
        "printed": _s(printed),
        "derived": _s(derived),
        "verdict": verdict,
        "explanation": explanation,
    }


def _line_explanation(la: LineAudit, a: Eq1Audit) -> str:
    row = _row_name(la.row)
    parts = [f"assigned to the {row} equation (row {la.row + 1} of P)"]
    if la.distance is not None:
        parts[0] += f"; {la.distance[0]} variable(s) / {la.distance[1]} term(s) differ from it"
    split = a.combined.get(la.row)
    if split and la.number != split[0][0]:
        parts.append(
            "compared with the part of the row that line(s) "
            f"{', '.join(map(str, split[0][: split[0].index(la.number)]))} leave out, plus the "
            "shared inertia term"
        )
    if (
        split
        and la.number == split[0][0]
        and any(f.verdict == "missing term(s)" for f in la.findings)
    ):
        others = ", ".join(map(str, split[0][1:]))
        parts.append(f"the missing terms are the part line(s) {others} are meant to supply")
    return "; ".join(parts)


def row_findings(a: Eq1Audit) -> dict[int, tuple[str, tuple[Finding, ...]]]:
    """Per derived row: which printed line(s) stand for it and their findings.

    A split row is represented by its combined reading; a row without a line is absent.
    """
    out: dict[int, tuple[str, tuple[Finding, ...]]] = {}
    for la in a.lines:
        if la.row is not None and la.row not in out:
            out[la.row] = (f"line {la.number}", la.findings)
    for i, (numbers, _comb, findings) in a.combined.items():
        out[i] = ("lines " + "+".join(map(str, numbers)), findings)
    return out


def _eq1_records(
    tr: _paper.Transcription, a: Eq1Audit, rows: Sequence[sp.Expr]
) -> list[dict[str, str]]:
    recs: list[dict[str, str]] = []
    printed_text = {ln.number: ln.expr for ln in tr.eq1_lines}
    latex = {ln.number: ln.latex for ln in tr.eq1_lines}

    for la in a.lines:
        num = str(la.number)
        if la.duplicate_of is not None:
            same = latex[la.number] == latex[la.duplicate_of]
            dup_row = next(x.row for x in a.lines if x.number == la.duplicate_of)
            recs.append(
                _eq_record(
                    f"E1-L{la.number}",
                    "Eq. (1)",
                    f"line {la.number}",
                    num,
                    _row_name(dup_row),
                    printed_text[la.number],
                    f"(row {_row_name(dup_row)} is line {la.duplicate_of})",
                    "duplicated line",
                    f"line {la.number} repeats line {la.duplicate_of} "
                    + ("character for character" if same else "term for term")
                    + f"; Eq. (1) prints {len(tr.eq1_lines)} lines for {len(COORDINATE_NAMES)} "
                    "equations",
                )
            )
            continue
        recs.append(
            _eq_record(
                f"E1-L{la.number}",
                "Eq. (1)",
                f"line {la.number}",
                num,
                _row_name(la.row),
                printed_text[la.number],
                la.target,
                verdict_of(la.findings),
                _line_explanation(la, a),
            )
        )
        for k, f in enumerate(la.findings, start=1):
            kinds = sorted({_KIND[v] for v in f.variables})
            recs.append(
                _eq_record(
                    f"E1-L{la.number}-{k}",
                    "Eq. (1)",
                    f"line {la.number}: {'/'.join(kinds)} term(s) {_names(f.variables)}",
                    num,
                    _row_name(la.row),
                    f.printed,
                    f.derived,
                    f.verdict,
                    f.explanation,
                )
            )

    for i, (numbers, comb, findings) in sorted(a.combined.items()):
        lines = "+".join(map(str, numbers))
        recs.append(
            _eq_record(
                f"E1-L{lines}",
                "Eq. (1)",
                f"lines {lines} (combined reading)",
                lines,
                _row_name(i),
                comb,
                rows[i],
                verdict_of(findings),
                f"lines {', '.join(map(str, numbers))} read as one {_row_name(i)} equation "
                "(their sum, the shared inertia term once); the implied matrices use this reading",
            )
        )
        for k, f in enumerate(findings, start=1):
            recs.append(
                _eq_record(
                    f"E1-L{lines}-{k}",
                    "Eq. (1)",
                    f"lines {lines}: {'/'.join(sorted({_KIND[v] for v in f.variables}))} term(s) "
                    f"{_names(f.variables)}",
                    lines,
                    _row_name(i),
                    f.printed,
                    f.derived,
                    f.verdict,
                    f.explanation,
                )
            )

    for i in a.missing_rows:
        recs.append(
            _eq_record(
                f"E1-row-{COORDINATE_NAMES[i]}",
                "Eq. (1)",
                f"{COORDINATE_NAMES[i]} equation",
                "",
                COORDINATE_NAMES[i],
                "(no printed line)",
                "",
                "missing line",
                f"no printed line is closer to the {COORDINATE_NAMES[i]} equation than to another",
            )
        )

    # the declared reading of l_l
    for r in tr.eq1_readings:
        with_sym = [ln.number for ln in tr.eq1_lines if r.printed in _symbol_names(ln.expr)]
        count = sum(_symbol_names(ln.expr).count(r.printed) for ln in tr.eq1_lines)
        read = _NS.get(r.read_as, sp.Symbol(r.read_as))
        agree = 0
        for la in a.lines:
            if la.number in with_sym and la.target is not None:
                T = terms(la.target)
                agree += sum(
                    1 for k, n in terms(la.expr).items() if k[1].has(read) and T.get(k) == n
                )
        recs.append(
            _eq_record(
                f"E1-read-{r.printed}",
                "Eq. (1)",
                f"symbol {r.printed}",
                ",".join(map(str, with_sym)),
                "",
                r.printed,
                r.read_as,
                "wrong symbol",
                f"{r.origin}: {r.reason} It occurs {count} times, in lines "
                f"{', '.join(map(str, with_sym))}; read as {r.read_as} (declared reading, applied "
                f"before every comparison), after which {agree} printed terms with {r.read_as} "
                "agree exactly with the derivation.",
            )
        )
    return recs


def _symbol_names(text: str) -> list[str]:
    return re.findall(r"[A-Za-z_][A-Za-z_0-9]*", text)


def _parse_plain(text: str) -> sp.Expr:
    return sp.parse_expr(text, local_dict=dict(_NS))


def _eq2_records(
    tr: _paper.Transcription, lm: LinearModel, imp: dict[str, sp.Matrix]
) -> list[dict[str, str]]:
    recs: list[dict[str, str]] = []
    eq2 = tr.eq2
    n = len(COORDINATE_NAMES)

    # P
    verdict = "agrees" if tuple(eq2.P) == COORDINATE_NAMES else "wrong index"
    recs.append(
        _eq_record(
            "E2-P",
            "Eq. (2)",
            "P",
            "",
            "",
            "[" + ", ".join(eq2.P) + "]^T",
            "[" + ", ".join(COORDINATE_NAMES) + "]^T",
            verdict,
            "the variable vector, in the order of the derived rows"
            if verdict == "agrees"
            else "the printed variable vector differs from the derived order",
        )
    )

    # M
    m = len(eq2.M_diag)
    recs.append(
        _eq_record(
            "E2-M",
            "Eq. (2)",
            "M (dimension)",
            "",
            "",
            f"diag[{' '.join(eq2.M_diag)}] ({m} entries)",
            f"diag[{' '.join(_s(lm.M[i, i]) for i in range(n))}] ({n}x{n})",
            "agrees" if m == n else "wrong dimension",
            f"M is printed with {m} diagonal entries for {n} coordinates"
            + (f" ({m - n} extra m1)" if m > n else ""),
        )
    )
    for i, entry in enumerate(eq2.M_diag):
        if i >= n:
            recs.append(
                _eq_record(
                    f"E2-M{i + 1}{i + 1}",
                    "Eq. (2)",
                    f"M[{i + 1},{i + 1}]",
                    "",
                    "",
                    entry,
                    "(no such entry)",
                    "wrong dimension",
                    f"entry {i + 1} of a {n}x{n} matrix",
                )
            )
            continue
        p = _parse_plain(entry)
        v = classify_entry(p, lm.M[i, i])
        expl = f"mass of the {COORDINATE_NAMES[i]} equation"
        ip = imp["M"][i, i]
        if sp.expand(ip - p) != 0:
            expl += (
                f"; the printed Eq. (1) implies {_s(ip)} here, so Eq. (2)'s M and Eq. (1) "
                "disagree and M decides"
                if v == "agrees"
                else f"; the printed Eq. (1) implies {_s(ip)}"
            )
        recs.append(
            _eq_record(
                f"E2-M{i + 1}{i + 1}",
                "Eq. (2)",
                f"M[{COORDINATE_NAMES[i]},{COORDINATE_NAMES[i]}]",
                "",
                COORDINATE_NAMES[i],
                p,
                lm.M[i, i],
                v,
                expl,
            )
        )
    off = [lm.M[i, j] for i in range(n) for j in range(n) if i != j]
    recs.append(
        _eq_record(
            "E2-M-off",
            "Eq. (2)",
            "M off-diagonal",
            "",
            "",
            "0 (diag)",
            "0" if not any(off) else off,
            "agrees" if not any(off) else "missing term(s)",
            f"diag[...] implies {n * n - n} zero off-diagonal entries",
        )
    )

    # R
    legible = sum(e != _paper.ILLEGIBLE for row in eq2.R for e in row)
    recs.append(
        _eq_record(
            "E2-R-stream",
            "Eq. (2)",
            "R (token stream)",
            "",
            "",
            " | ".join(eq2.R_tokens_latex),
            f"{n}x{n} = {n * n} entries",
            "illegible",
            f"{len(eq2.R_tokens_latex)} tokens for {n * n} entries (the last cut off); {legible} "
            f"placed. {_paper.R_PLACEMENT}",
        )
    )
    for i in range(n):
        for j in range(n):
            entry = eq2.R[i][j]
            name = f"R[{COORDINATE_NAMES[i]},{COORDINATE_NAMES[j]}]"
            d = lm.R[i, j]
            ip = imp["R"][i, j]
            iv = classify_entry(ip, d)
            if entry == _paper.ILLEGIBLE:
                recs.append(
                    _eq_record(
                        f"E2-R{i + 1}{j + 1}",
                        "Eq. (2)",
                        name,
                        "",
                        COORDINATE_NAMES[i],
                        _paper.ILLEGIBLE,
                        d,
                        "illegible",
                        f"position not legible in the text; Eq. (1) implies {_s(ip)} ({iv})",
                    )
                )
            else:
                p = _parse_plain(entry)
                v = classify_entry(p, d)
                recs.append(
                    _eq_record(
                        f"E2-R{i + 1}{j + 1}",
                        "Eq. (2)",
                        name,
                        "",
                        COORDINATE_NAMES[i],
                        entry,
                        d,
                        v,
                        f"legible entry (token {i * n + j + 1} of the stream); Eq. (1) implies "
                        f"{_s(ip)} ({iv})",
                    )
                )

    # K and Q
    recs.append(
        _eq_record(
            "E2-K",
            "Eq. (2)",
            "K",
            "",
            "",
            eq2.K,
            lm.K.tolist(),
            "missing in text" if eq2.K == _paper.MISSING else "illegible",
            "the extracted text has no K; its entries get verdicts from what Eq. (1) implies "
            "(group 'implied by Eq. (1)')",
        )
    )
    Q = lm.Ku * u + lm.Cu * ud
    recs.append(
        _eq_record(
            "E2-Q",
            "Eq. (2)",
            "Q(t)",
            "",
            "",
            eq2.Q,
            list(Q),
            "missing in text" if eq2.Q == _paper.MISSING else "illegible",
            "the extracted text has no Q(t) = Ku u + Cu u_dot; Ku and Cu get verdicts from what "
            "Eq. (1) implies",
        )
    )
    return recs


def implied_matrices(a: Eq1Audit) -> dict[str, sp.Matrix]:
    """The matrices ``M, R, K, Ku, Cu`` implied by the assigned printed lines of Eq. (1).

    Row ``i`` is the Jacobian of the printed equation assigned to derived row ``i`` (the combined
    reading for a split row); a missing row is zero.
    """
    E = sp.Matrix([e if e is not None else sp.S.Zero for e in a.implied])
    return {
        "M": E.jacobian(qdd),
        "R": E.jacobian(qd),
        "K": E.jacobian(q),
        "Ku": -E.jacobian(u),
        "Cu": -E.jacobian(ud),
    }


def _implied_records(
    a: Eq1Audit, lm: LinearModel, imp: dict[str, sp.Matrix]
) -> list[dict[str, str]]:
    recs: list[dict[str, str]] = []
    cols = {"M": qdd, "R": qd, "K": q, "Ku": u, "Cu": ud}
    per_row = row_findings(a)
    source = {i: per_row[i][0] if i in per_row else "no line" for i in range(len(COORDINATE_NAMES))}
    verdicts: dict[str, dict[tuple[int, int], str]] = {}
    for name, M in imp.items():
        D = lm.as_dict()[name]
        verdicts[name] = {}
        agree_zero = 0
        for i in range(M.rows):
            for j in range(M.cols):
                p, d = sp.expand(M[i, j]), sp.expand(D[i, j])
                if p == 0 and d == 0:
                    agree_zero += 1
                    continue
                v = classify_entry(p, d)
                verdicts[name][(i, j)] = v
                var = cols[name][j]
                expl = f"from {source[i]}"
                if v != "agrees":
                    causes = [
                        f"{f.verdict}: {f.explanation}"
                        for f in per_row.get(i, ("", ()))[1]
                        if var in f.variables
                    ]
                    expl += ("; " + "; ".join(dict.fromkeys(causes))) if causes else ""
                    if i not in per_row:
                        expl += "; no printed line stands for this row (missing line)"
                cname = str(var).replace("_ddot", "").replace("_dot", "")
                recs.append(
                    _eq_record(
                        f"IMP-{name}[{COORDINATE_NAMES[i]},{cname}]",
                        "implied by Eq. (1)",
                        f"{name}[{COORDINATE_NAMES[i]},{cname}]",
                        source[i].split(" ", 1)[-1],
                        COORDINATE_NAMES[i],
                        p,
                        d,
                        v,
                        expl,
                    )
                )
        recs.append(
            _eq_record(
                f"IMP-{name}-zeros",
                "implied by Eq. (1)",
                f"{name} zero entries",
                "",
                "",
                0,
                0,
                "agrees",
                f"{agree_zero} entries are zero in both",
            )
        )
    for name in ("M", "R", "K"):
        M = imp[name]
        asym = [
            (i, j)
            for i in range(M.rows)
            for j in range(i + 1, M.cols)
            if sp.expand(M[i, j] - M[j, i]) != 0
        ]
        dsym = lm.as_dict()[name].is_symmetric()
        if asym:
            i, j = asym[0]
            expl = (
                f"{len(asym)} pair(s) differ, e.g. {name}[{COORDINATE_NAMES[i]},"
                f"{COORDINATE_NAMES[j]}] = {_s(M[i, j])} but {name}[{COORDINATE_NAMES[j]},"
                f"{COORDINATE_NAMES[i]}] = {_s(M[j, i])}; the derived {name} is "
                + (
                    "symmetric, as it must be for masses, springs and dampers (it is a Hessian of "
                    "T, V or D)"
                    if dsym
                    else "not symmetric either"
                )
                + "; the verdict lists those of the entries involved"
            )
            entry_verdicts = [
                verdicts[name].get(k, "agrees") for ij in asym for k in (ij, ij[::-1])
            ]
            verdict = "; ".join(dict.fromkeys(v for v in entry_verdicts if v != "agrees"))
        else:
            expl, verdict = f"the implied {name} is symmetric, like the derived one", "agrees"
        recs.append(
            _eq_record(
                f"IMP-{name}-symmetry",
                "implied by Eq. (1)",
                f"{name} symmetry",
                "",
                "",
                "symmetric" if not asym else "not symmetric",
                "symmetric" if dsym else "not symmetric",
                verdict or "agrees",
                expl,
            )
        )
    return recs


def equation_audit(
    transcription: _paper.Transcription | None = None,
    derived: LinearModel | None = None,
) -> pd.DataFrame:
    """The equation audit as a table (columns: :data:`EQUATION_COLUMNS`).

    Parameters
    ----------
    transcription : Transcription, optional
        The transcription to audit; defaults to :data:`derivation.paper.PAPER`.
    derived : LinearModel, optional
        The derived matrices; defaults to :func:`derivation.equations.linear_matrices`.

    Returns
    -------
    pandas.DataFrame
        One row per printed line, per classified term, per combined reading, per matrix entry.
    """
    tr = transcription or _paper.PAPER
    lm = derived or linear_matrices()
    rows = [sp.expand(e) for e in (lm.M * qdd + lm.R * qd + lm.K * q - lm.Ku * u - lm.Cu * ud)]
    a = audit_eq1(tr, rows)
    recs = _eq1_records(tr, a, rows)
    imp = implied_matrices(a)
    recs += _eq2_records(tr, lm, imp)
    recs += _implied_records(a, lm, imp)
    return pd.DataFrame(recs, columns=list(EQUATION_COLUMNS))


# --------------------------------------------------------------------------------------------------
# Claims audit
# --------------------------------------------------------------------------------------------------


def _pos(*names: str) -> dict[str, sp.Symbol]:
    return {n: sp.Symbol(n, positive=True) for n in names}


_CNS = {
    **_pos(
        "sigma_max",
        "m",
        "delta_r",
        "F_r",
        "r_0",
        "r_1",
        "E_1",
        "E_2",
        "v_1",
        "v_2",
        "Delta_x",
        "Delta_l",
        "I_x",
        "I_y",
        "a",
        "b",
        "c",
        "h",
        "H",
        "T",
        "T_a",
        "T_b",
        "T_c",
        "T_d",
        "t_0",
        "v_0",
        "v_o",
        "omega",
        "l_1",
        "l_2",
        "A",
        "m_a",
        "m_b",
    ),
    "z": sp.Symbol("z", real=True),
    "beta": sp.Symbol("beta", real=True),
    "t": sp.Symbol("t", nonnegative=True),
    "n": sp.Symbol("n", integer=True, nonnegative=True),
}


def _p(text: str) -> sp.Expr:
    return sp.parse_expr(text, local_dict=dict(_CNS))


def _c(name: str) -> sp.Symbol:
    return _CNS[name]


@dataclass
class _Claims:
    recs: list[dict[str, object]]

    def add(
        self,
        id_: str,
        source: str,
        quantity: str,
        printed: str,
        paper: float,
        ours: float,
        unit: str,
        verdict: str,
        explanation: str,
        claim: str = "",
        needs_simulation: bool = False,
    ) -> None:
        ratio = ours / paper if _finite(paper) and _finite(ours) and paper != 0 else math.nan
        self.recs.append(
            {
                "id": id_,
                "source": source,
                "claim": claim,
                "quantity": quantity,
                "printed": printed,
                "paper": float(paper),
                "ours": float(ours),
                "ratio": ratio,
                "unit": unit,
                "verdict": verdict,
                "explanation": explanation,
                "needs_simulation": needs_simulation,
            }
        )


def _finite(x: float) -> bool:
    return x is not None and math.isfinite(x)


def _tol_printed(printed_value: str) -> float:
    """Half a unit of the last printed digit of a number string ('0.73' -> 0.005)."""
    s = printed_value.strip()
    if "." in s:
        return 0.5 * 10.0 ** -len(s.split(".")[1])
    return 0.5


def _tol(qty: _paper.Quantity) -> float:
    """Half a unit of the last digit with which ``qty`` is printed, in SI units."""
    for tok in re.findall(r"\d+(?:\.\d+)?", qty.printed):
        if float(tok) == qty.value:
            return _tol_printed(tok) * _paper.UNIT_TO_SI[qty.unit]
    raise ValueError(f"{qty.value} is not in its printed text {qty.printed!r}")


def _agrees(paper: float, ours: float, tol: float) -> str:
    return "agrees" if abs(paper - ours) <= tol else "differs"


# -- excitation helpers ----------------------------------------------------------------------------


@dataclass(frozen=True)
class _Piece:
    rhs: sp.Expr
    lower: sp.Expr
    lower_closed: bool
    upper: sp.Expr
    upper_closed: bool


def _apply_readings(exc: _paper.Excitation, read: bool) -> tuple[list[_Piece], str, bool]:
    """Parse the ranged pieces of an excitation, with or without its declared readings.

    Returns
    -------
    pieces : list of _Piece
        The pieces that carry a printed range.
    delay_function : str
        Name of the function the delay line (``u_1 = u_2(t + t_0)``) refers to ('' if none).
    delay_has_argument : bool
        Whether the delay line's left-hand side carries its argument ``(t)``.
    """
    subs: dict[sp.Symbol, sp.Expr] = {}
    func_map: dict[str, str] = {}
    bounds: dict[tuple[int, str], str] = {}
    lhs_fix: set[str] = set()
    if read:
        for r in exc.readings:
            if r.kind == "symbol":
                subs[_c(r.printed)] = _p(r.read_as)
            elif r.kind == "function":
                func_map[r.printed] = r.read_as
            elif r.kind == "bound":
                bounds[(r.piece, r.printed)] = r.read_as
            elif r.kind == "lhs":
                lhs_fix.add(r.printed)
    pieces: list[_Piece] = []
    fname, has_arg = "", True
    for k, pc in enumerate(exc.pieces):
        rhs = _p(pc.rhs)
        calls = rhs.atoms(AppliedUndef)
        if calls:  # a delay line u_1(t) = u_2(t + t_0)
            name = next(iter(calls)).func.__name__
            fname = func_map.get(name, name)
            has_arg = pc.lhs_has_argument or pc.lhs in lhs_fix
            continue
        if pc.lower is None or pc.upper is None:
            continue  # an explicit line without its own range (u_1a of Eq. (5))
        lo = bounds.get((k, pc.lower), pc.lower)
        hi = bounds.get((k, pc.upper), pc.upper)
        pieces.append(
            _Piece(
                rhs.xreplace(subs),
                _p(lo).xreplace(subs),
                bool(pc.lower_closed),
                _p(hi).xreplace(subs),
                bool(pc.upper_closed),
            )
        )
    return pieces, fname, has_arg


def _undefined(exc: _paper.Excitation) -> list[str]:
    allowed = {"t", "n", "H", "t_0", exc.period.lhs, "omega", "oo"}
    names: set[str] = set()
    for pc in exc.pieces:
        for text in (pc.rhs, pc.lower, pc.upper):
            if text:
                e = sp.parse_expr(text, local_dict=dict(_CNS))
                names |= {str(s) for s in e.free_symbols}
    return sorted(names - allowed)


def _dimensionless_offsets(exc: _paper.Excitation) -> list[str]:
    out = []
    for k, pc in enumerate(exc.pieces):
        for side in ("lower", "upper"):
            text = getattr(pc, side)
            if not text or text in ("0", "oo"):
                continue
            for term in sp.Add.make_args(sp.expand(_p(text))):
                if not term.free_symbols:
                    out.append(
                        f"piece {k + 1} {side} bound {text}: the number {term} is added to a time"
                    )
    return out


def _chain(pieces: list[_Piece]) -> tuple[list[str], bool]:
    """Check that the pieces tile [0, oo) for every n, without gap or overlap."""
    n = _c("n")
    probe = {s: 1 for p in pieces for s in (p.lower.free_symbols | p.upper.free_symbols)}
    order = sorted(pieces, key=lambda p: float(p.lower.subs(probe).subs(n, 0)))
    issues: list[str] = []
    first = order[0]
    if sp.expand(first.lower.subs(n, 0)) != 0 or not first.lower_closed:
        issues.append(
            f"t = 0 is not covered (first piece starts at {first.lower.subs(n, 0)}, "
            f"{'closed' if first.lower_closed else 'open'})"
        )
    pairs = [(order[i], order[i + 1], False) for i in range(len(order) - 1)]
    pairs.append((order[-1], order[0], True))
    for a, b, wrap in pairs:
        nxt = b.lower.subs(n, n + 1) if wrap else b.lower
        gap = sp.expand(nxt - a.upper)
        where = f"{sp.sstr(a.upper)} | {sp.sstr(nxt)}"
        if gap != 0:
            issues.append(f"junction {where}: the next piece starts {sp.sstr(gap)} after this ends")
        elif a.upper_closed and b.lower_closed:
            issues.append(f"junction {where}: both sides closed (a point defined twice)")
        elif not a.upper_closed and not b.lower_closed:
            issues.append(f"junction {where}: both sides open (a point not covered)")
    return issues, not issues


def _junction_values(pieces: list[_Piece]) -> list[tuple[str, sp.Expr, sp.Expr]]:
    n, t = _c("n"), _c("t")
    probe = {s: 1 for p in pieces for s in (p.lower.free_symbols | p.upper.free_symbols)}
    order = sorted(pieces, key=lambda p: float(p.lower.subs(probe).subs(n, 0)))
    out = []
    for i, a in enumerate(order):
        b = order[(i + 1) % len(order)]
        wrap = i + 1 == len(order)
        left = sp.expand(a.rhs.subs(t, a.upper))
        lo = b.lower.subs(n, n + 1) if wrap else b.lower
        right = sp.expand((b.rhs.subs(n, n + 1) if wrap else b.rhs).subs(t, lo))
        out.append((sp.sstr(a.upper), left, right))
    return out


def _range_values(pieces: list[_Piece]) -> tuple[list[sp.Expr], bool | None]:
    """Values at the ends of every piece (pieces are at most linear in t), inside [0, H]?"""
    t, H = _c("t"), _c("H")
    vals = []
    for p in pieces:
        if sp.degree(p.rhs, t) > 1:
            return [], None
        vals += [sp.expand(p.rhs.subs(t, p.lower)), sp.expand(p.rhs.subs(t, p.upper))]
    known = {H, _c("n")}
    if any(v.free_symbols - known for v in vals):
        return vals, None
    ok = all(
        sp.expand(v).free_symbols <= {H}
        and (
            v == 0
            or sp.expand(v - H) == 0
            or (sp.ask(sp.Q.nonnegative(v)) and sp.ask(sp.Q.nonnegative(H - v)))
        )
        for v in vals
    )
    return vals, ok


def _excitation_rows(c: _Claims, tr: _paper.Transcription, num: dict[sp.Symbol, float]) -> None:
    for exc in tr.excitations:
        lab = exc.label
        eid = lab.replace("Eq. (", "Eq").replace(")", "")
        undefined = _undefined(exc)
        pieces_lit, fname_lit, has_arg_lit = _apply_readings(exc, read=False)
        pieces, _fname, _has_arg = _apply_readings(exc, read=True)

        # symbols used
        problems = []
        if undefined:
            problems.append(
                f"undefined symbol(s) {', '.join(undefined)} (the period is "
                f"{exc.period.lhs}, the amplitude H)"
            )
        if fname_lit and fname_lit != exc.defines:
            problems.append(f"the delay line uses {fname_lit} but the pieces define {exc.defines}")
        if not has_arg_lit:
            problems.append("a delay line's left-hand side has no argument (t)")
        offs = _dimensionless_offsets(exc)
        problems += offs
        readings = "; ".join(f"{r.printed} -> {r.read_as}" for r in exc.readings)
        c.add(
            f"{eid}-symbols",
            lab,
            f"symbols of the {exc.name} excitation",
            exc.latex,
            math.nan,
            math.nan,
            "",
            "inconsistent" if problems else "agrees",
            ("; ".join(problems) + (f". Declared readings: {readings}." if readings else ""))
            if problems
            else "every symbol is defined in Sec. 2.3"
            + (f"; the delay refers to {exc.defines}" if fname_lit else ""),
        )

        if len(pieces) < 2:  # Eq. (5): one printed range
            p = pieces[0]
            w = _c("omega")
            period = 2 * sp.pi / w
            Ta = _p(exc.period.rhs)
            omega = _p(tr.omega.rhs)
            same = sp.cancel(period.subs(w, omega) - Ta) == 0
            c.add(
                f"{eid}-period",
                lab,
                "period 2*pi/omega of u_2a vs T_a",
                f"{tr.omega.latex}; {exc.period.latex}",
                float(Ta.subs(num)),
                float(period.subs(w, omega).subs(num)),
                "s",
                "agrees" if same else "inconsistent",
                f"2*pi/omega with omega = {tr.omega.rhs} is {sp.sstr(period.subs(w, omega))}, "
                f"T_a = {exc.period.rhs}",
            )
            lo_open = not p.lower_closed and p.lower == 0
            c.add(
                f"{eid}-coverage",
                lab,
                "time range of u_2a",
                "t ∈ (0, +∞)",
                math.nan,
                math.nan,
                "s",
                "agrees",
                "covers (0, oo)"
                + (
                    "; t = 0 itself is excluded by the open bracket, which is "
                    "harmless (u_2a is continuous, u_2a(0) = 0)"
                    if lo_open
                    else ""
                ),
            )
            c.add(
                f"{eid}-range",
                lab,
                "range of u_2a",
                sp.sstr(p.rhs),
                math.nan,
                math.nan,
                "m",
                "agrees",
                f"{sp.sstr(p.rhs)} spans [-H, H]: peak-to-peak 2H, whereas the triangular, "
                "stepped and pulsed models span [0, H] (peak-to-peak H); 'amplitude H' means "
                "different things across Eqs. (5)-(8)",
            )
            continue

        # coverage of [0, oo) as printed and as read
        issues_lit, ok_lit = _chain(pieces_lit)
        issues, ok = _chain(pieces)
        c.add(
            f"{eid}-coverage-printed",
            lab,
            "pieces tile [0, oo) for every n in N (as printed)",
            "; ".join(f"[{p.lower}, {p.upper}]" for p in exc.pieces if p.lower),
            math.nan,
            math.nan,
            "s",
            "agrees" if ok_lit else "inconsistent",
            "no gap, no overlap" if ok_lit else "; ".join(issues_lit),
        )
        if exc.readings:
            c.add(
                f"{eid}-coverage-read",
                lab,
                "pieces tile [0, oo) for every n in N (declared readings)",
                readings,
                math.nan,
                math.nan,
                "s",
                "agrees" if ok else "inconsistent",
                "no gap, no overlap: each junction is closed on exactly one side"
                if ok
                else "; ".join(issues),
            )
        # period
        n = _c("n")
        lows = sorted(
            (p.lower for p in pieces),
            key=lambda e: float(e.subs(n, 0).subs({s: 1 for s in e.free_symbols})),
        )
        step = sp.expand(lows[0].subs(n, n + 1) - lows[0])
        Tsym = _c(exc.period.lhs)
        c.add(
            f"{eid}-period",
            lab,
            f"the pieces repeat with {exc.period.lhs}",
            exc.period.latex,
            math.nan,
            math.nan,
            "s",
            "agrees" if sp.expand(step - Tsym) == 0 else "inconsistent",
            f"the first piece's lower bound advances by {sp.sstr(step)} per n",
        )
        # range
        vals_lit, ok_r_lit = _range_values(pieces_lit)
        vals, ok_r = _range_values(pieces)
        if ok_r_lit is None:
            c.add(
                f"{eid}-range-printed",
                lab,
                "values within [0, H] (as printed)",
                "; ".join(p.rhs for p in exc.pieces if p.lower),
                math.nan,
                math.nan,
                "m",
                "not determined",
                "the end values "
                + ", ".join(sp.sstr(v) for v in vals_lit)
                + " contain undefined symbols",
            )
        c.add(
            f"{eid}-range",
            lab,
            "values within [0, H]" + (" (declared readings)" if exc.readings else ""),
            "; ".join(p.rhs for p in exc.pieces if p.lower),
            math.nan,
            math.nan,
            "m",
            "agrees" if ok_r else "inconsistent",
            "end values of the pieces: " + ", ".join(sorted({sp.sstr(v) for v in vals})),
        )
        # continuity (the triangular wave must be continuous; steps and pulses jump by design)
        jv = _junction_values(pieces)
        if exc.name == "triangular":
            jv_lit = _junction_values(pieces_lit)
            bad_lit = [(w, a_, b_) for w, a_, b_ in jv_lit if sp.expand(a_ - b_) != 0]
            c.add(
                f"{eid}-continuity-printed",
                lab,
                "continuity at the junctions (as printed)",
                exc.latex,
                math.nan,
                math.nan,
                "m",
                "agrees" if not bad_lit else "inconsistent",
                "; ".join(f"at {w}: {sp.sstr(a_)} vs {sp.sstr(b_)}" for w, a_, b_ in bad_lit)
                or "continuous",
            )
            bad = [(w, a_, b_) for w, a_, b_ in jv if sp.expand(a_ - b_) != 0]
            c.add(
                f"{eid}-continuity-read",
                lab,
                "continuity at the junctions (declared readings)",
                readings,
                math.nan,
                math.nan,
                "m",
                "agrees" if not bad else "inconsistent",
                "; ".join(f"at {w}: {sp.sstr(a_)} -> {sp.sstr(b_)}" for w, a_, b_ in jv)
                + ("" if not bad else " (jump)"),
            )
            # the printed '2' of the second piece is T_b/2 at the paper's own v0
            for r in exc.readings:
                if r.kind == "bound":
                    off = sp.expand(_p(r.printed) - _p(r.read_as))
                    # off is linear in the period: off = alpha * T + beta = 0
                    alpha, beta = off.coeff(Tsym), off.subs(Tsym, 0)
                    Tb = [sp.cancel(-beta / alpha)] if alpha != 0 else []
                    Tb_val = float(_p(exc.period.rhs).xreplace({_c("v_o"): _c("v_0")}).subs(num))
                    c.add(
                        f"{eid}-bound-2",
                        lab,
                        f"the printed bound {r.printed} vs {r.read_as}",
                        r.printed,
                        2.0,
                        Tb_val / 2,
                        "s",
                        "agrees" if Tb and abs(float(Tb[0]) - Tb_val) < 1e-12 else "differs",
                        f"{r.printed} equals {r.read_as} only for {exc.period.lhs} = "
                        f"{', '.join(map(sp.sstr, Tb))} s; at the paper's v0 = "
                        f"{num[_c('v_0')]} m/s and Delta_l = {num[_c('Delta_l')]} m, "
                        f"{exc.period.lhs} = {Tb_val:g} s: the printed 2 is {exc.period.lhs}/2 "
                        "in seconds, a substituted value",
                    )
        else:
            c.add(
                f"{eid}-jumps",
                lab,
                "values at the junctions",
                exc.latex,
                math.nan,
                math.nan,
                "m",
                "agrees",
                "; ".join(f"at {w}: {sp.sstr(a_)} -> {sp.sstr(b_)}" for w, a_, b_ in jv)
                + f" (the {exc.name} excitation jumps by design)",
            )
        if exc.name == "pulsed":
            hp = next(p for p in pieces if p.rhs != 0)
            width = sp.nsimplify(sp.expand((hp.upper - hp.lower) / Tsym))
            pw = tr.sec23["pulse_width"]
            c.add(
                f"{eid}-width",
                lab,
                "pulse width / T_d",
                pw.printed,
                pw.si,
                float(width),
                "1",
                "agrees" if abs(float(width) - pw.si) < 1e-12 else "differs",
                f"the H piece spans {sp.sstr(hp.lower)} .. {sp.sstr(hp.upper)}",
            )


def claims_audit(transcription: _paper.Transcription | None = None) -> pd.DataFrame:
    """The claims audit as a table (columns: :data:`CLAIM_COLUMNS`).

    Parameters
    ----------
    transcription : Transcription, optional
        The transcription to audit; defaults to :data:`derivation.paper.PAPER`.

    Returns
    -------
    pandas.DataFrame
        One row per recomputed equation or number, and one per claim that needs a simulation.
    """
    tr = transcription or _paper.PAPER
    c = _Claims([])
    t1, s2, s23, s24, s31 = tr.table1, tr.sec2, tr.sec23, tr.sec24, tr.sec31
    v0 = s31["v0"].si
    dl = s23["Delta_l"].si
    l1, l2 = t1["l1"].si, t1["l2"].si
    num = {_c("v_0"): v0, _c("Delta_l"): dl, _c("l_1"): l1, _c("l_2"): l2}

    # ---- Eq. (4) and the periods ---------------------------------------------------------------
    t0 = float(_p(tr.eq4.rhs).subs(num))
    c.add(
        "Eq4-t0",
        "Eq. (4)",
        "t0 = (l1 + l2)/v0 at Table 1 and v0 = 2.5 m/s",
        tr.eq4.latex,
        math.nan,
        t0,
        "s",
        "computed",
        f"(l1 + l2)/v0 = ({l1:g} + {l2:g}) m / {v0:g} m/s; the paper prints no value",
    )
    periods = {}
    for exc in tr.excitations:
        T = _p(exc.period.rhs).xreplace({_c("v_o"): _c("v_0")})
        periods[exc.period.lhs] = T
        c.add(
            f"period-{exc.period.lhs}",
            "Sec. 2.3",
            f"{exc.period.lhs} at v0 = 2.5 m/s",
            exc.period.latex,
            math.nan,
            float(T.subs(num)),
            "s",
            "computed",
            f"{exc.period.lhs} = {sp.sstr(T)}; {t0 / float(T.subs(num)):.3g} periods per "
            f"delay t0 (phase lag {2 * t0 / float(T.subs(num)):.3g}π)",
        )
    omega = _p(tr.omega.rhs)
    Ta = periods["T_a"]
    c.add(
        "omega-Ta",
        "Sec. 2.3",
        "omega = 2*pi/T_a",
        tr.omega.latex,
        float(omega.subs(num)),
        float((2 * sp.pi / Ta).subs(num)),
        "rad/s",
        "agrees" if sp.cancel(omega - 2 * sp.pi / Ta) == 0 else "inconsistent",
        f"2*pi/T_a = {sp.sstr(sp.cancel(2 * sp.pi / Ta))}, printed omega = {tr.omega.rhs}",
    )

    # ---- Eqs. (5)-(8) --------------------------------------------------------------------------
    _excitation_rows(c, tr, num)

    # ---- Eqs. (9)-(14): contact ----------------------------------------------------------------
    f = {k: _p(v.rhs) for k, v in tr.contact.items()}
    z, m, dr, sig = _c("z"), _c("m"), _c("delta_r"), _c("sigma_max")
    F = _c("F_r")
    integral = sp.integrate(f["eq9"], (z, -m, m), manual=True) * dr
    c.add(
        "Eq10-integral",
        "Eq. (10)",
        "F_r = delta_r * integral of Eq. (9) over z in [-m, m]",
        tr.contact["eq10"].latex,
        math.nan,
        math.nan,
        "N",
        "agrees" if sp.expand(integral - f["eq10"]) == 0 else "differs",
        f"delta_r * integral = {sp.sstr(integral)}; printed {tr.contact['eq10'].rhs}",
    )
    # F = (pi m/2) delta sigma with m = sqrt(F X): squaring, F^2 = F g  ->  F = g (F != 0)
    rhs10 = f["eq10"].subs(m, f["eq11"])
    g = sp.cancel(rhs10**2 / F)
    sol = [g] if not g.has(F) else []
    ok12 = len(sol) == 1 and sp.cancel(sol[0] - f["eq12"]) == 0
    c.add(
        "Eq12-substitution",
        "Eq. (12)",
        "Eq. (11) substituted into Eq. (10), solved for F_r",
        tr.contact["eq12"].latex,
        math.nan,
        math.nan,
        "N",
        "agrees" if ok12 else "differs",
        f"nonzero solution F_r = {sp.sstr([sp.factor(x) for x in sol])}; "
        f"printed {tr.contact['eq12'].rhs}",
    )
    eps13 = sp.cancel(f["eq13"].subs(_c("beta"), 0))
    eps14 = sp.cancel(f["eq14"] / _c("E_1"))
    ratio = sp.cancel(eps13 / eps14)
    c.add(
        "Eq14-vs-13",
        "Eq. (14)",
        "epsilon of Eq. (13) at beta = 0 vs sigma_max/E_1 of Eq. (14)",
        tr.contact["eq14"].latex,
        math.nan,
        math.nan,
        "1",
        "agrees" if abs(ratio) == 1 else "differs",
        f"Eq. (13) at beta = 0 gives {sp.sstr(eps13)}, Eq. (14) uses {sp.sstr(eps14)} (ratio "
        f"{sp.sstr(ratio)}): Eq. (14) takes the magnitude of a compressive (negative) strain",
    )

    cn = {
        _c("r_0"): s24["r0"].si,
        _c("r_1"): s24["r1"].si,
        dr: s24["delta_r"].si,
        _c("E_1"): s24["E1"].si,
        _c("E_2"): s24["E2"].si,
        _c("v_1"): s24["nu1"].si,
        _c("v_2"): s24["nu2"].si,
    }
    eps_max = s24["strain_limit"].si
    dx_lim = eps_max * (cn[_c("r_0")] - cn[_c("r_1")])
    Fdx = f["eq12"].subs(sig, f["eq14"])  # F_r(Delta_x): Eq. (14) in Eq. (12)
    dx = _c("Delta_x")
    F_lim = float(Fdx.subs(cn).subs(dx, dx_lim))
    pre = s24["preload"]
    c.add(
        "preload",
        "Sec. 2.4 / Fig. 6",
        "contact force at the strain limit 0.1 (Eqs. 12, 14)",
        pre.printed,
        pre.si,
        F_lim,
        "N",
        verdicts.numeric(pre.si, F_lim, about=True).verdict,
        f"Delta_x = 0.1 (r0 - r1) = {dx_lim * 1e3:.3g} mm, sigma_max = E1 * 0.1 = "
        f"{cn[_c('E_1')] * eps_max / 1e6:.3g} MPa, F_r = {F_lim:.4g} N, within "
        f"{ABOUT:.0%} of 'about 500 N'",
        claim="S24-preload",
    )
    c.add(
        "Delta_x-limit",
        "Sec. 2.4",
        "roller deformation at the strain limit",
        "ε ≤ 0.1",
        math.nan,
        dx_lim,
        "m",
        "computed",
        f"Eq. (14): Delta_x = epsilon (r0 - r1) = 0.1 x {(cn[_c('r_0')] - cn[_c('r_1')]) * 1e3:g}"
        f" mm; Eq. (14) in Eq. (12) makes F_r = K Delta_x^{sp.degree(Fdx, dx)} with K = "
        f"{float((Fdx / dx**2).subs(cn)):.4g} N/m^2 (the curve of Fig. 6)",
        claim="S24-preload",
    )
    m_hertz = float(f["eq11"].subs(cn).subs(F, F_lim))
    r0 = cn[_c("r_0")]
    m_geo = r0 * math.sin(math.acos(1 - dx_lim / r0))
    c.add(
        "m-hertz-vs-geometry",
        "Eqs. (11), (13)",
        "contact half-width: Hertz (Eq. 11) vs chord of the flattened roller",
        "β ∈ [-arcsin(m/r0), arcsin(m/r0)]",
        m_hertz,
        m_geo,
        "m",
        verdicts.numeric(m_hertz, m_geo).verdict,
        f"at F_r = {F_lim:.4g} N Eq. (11) gives m = {m_hertz * 1e3:.4g} mm; Eq. (13)'s range of "
        f"beta implies the chord half-width r0 sin(acos(1 - Delta_x/r0)) = {m_geo * 1e3:.4g} mm "
        f"at Delta_x = {dx_lim * 1e3:.3g} mm ('paper' is the Hertz value)",
    )
    k1 = t1["k1"]
    k_tan = float(sp.diff(Fdx, dx).subs(cn).subs(dx, dx_lim))
    k_sec = F_lim / dx_lim
    c.add(
        "k1-tangent",
        "Table 1 / Eqs. (12), (14)",
        "roller stiffness dF/dDelta_x at the strain limit vs k1",
        k1.printed,
        k1.si,
        k_tan,
        "N/m",
        verdicts.numeric(k1.si, k_tan).verdict,
        f"the linearized (tangent) contact stiffness is 2 F_r/Delta_x = {k_tan / 1e3:.4g} N/mm; "
        "the paper does not say how k1 was obtained",
    )
    c.add(
        "k1-secant",
        "Table 1 / Eqs. (12), (14)",
        "roller stiffness F_r/Delta_x at the strain limit vs k1",
        k1.printed,
        k1.si,
        k_sec,
        "N/m",
        verdicts.numeric(k1.si, k_sec).verdict,
        f"the secant stiffness F_r/Delta_x = {k_sec / 1e3:.4g} N/mm is "
        f"{abs(k_sec / k1.si - 1):.1%} above Table 1's k1",
    )

    # ---- Eq. (15): deflections -----------------------------------------------------------------
    Fw = s24["preload_for_w"].si
    wn = {
        F: Fw,
        _c("Delta_l"): dl,
        _c("E_2"): s24["E2"].si,
        _c("I_x"): s24["Ix"].si,
        _c("I_y"): s24["Iy"].si,
    }
    wx = float(f["eq15x"].subs(wn))
    wy = float(f["eq15y"].subs(wn))
    for key, ours, lab in (("wx", wx, "x"), ("wy", wy, "y")):
        pq = s24[key]
        tol = _tol(pq)
        v = _agrees(pq.si, ours, tol)
        c.add(
            f"Eq15-w{lab}",
            "Eq. (15)",
            f"w_{lab} = F_r Delta_l^3/(48 E2 I_{lab}) at 500 N",
            pq.printed,
            pq.si,
            ours,
            "m",
            v,
            f"{Fw:g} N x {dl:g}^3 m^3 / (48 x {s24['E2'].si:.3g} Pa x "
            f"{wn[_c('I_' + lab)]:.3g} m^4) = {ours * 1e3:.4g} mm"
            + ("" if v == "agrees" else f": the printed value is {pq.si / ours:.3g} times ours"),
            claim="S24-deflections",
        )
    ratio_p = s24["wy"].si / s24["wx"].si
    ratio_i = s24["Ix"].si / s24["Iy"].si
    c.add(
        "Eq15-wy-over-wx",
        "Eq. (15) / Sec. 2.4",
        "w_y/w_x vs I_x/I_y",
        f"{s24['wy'].printed}, {s24['wx'].printed}; {s24['Ix'].printed}, {s24['Iy'].printed}",
        ratio_p,
        ratio_i,
        "1",
        "inconsistent" if (ratio_p > 1) != (ratio_i > 1) else "agrees",
        f"Eq. (15) makes w inversely proportional to I, so w_y/w_x must equal I_x/I_y = "
        f"{ratio_i:.4g}: with I_y > I_x, w_y > w_x is impossible; the printed w_y/w_x = "
        f"{ratio_p:.4g} is {ratio_p / ratio_i:.3g} x I_x/I_y (a decimal slip in w_y)",
        claim="S24-deflections",
    )

    # ---- Eq. (16): T-section -------------------------------------------------------------------
    a, b, cc, h = _c("a"), _c("b"), _c("c"), _c("h")
    x, y = sp.symbols("x y", real=True)
    regions = (((-a / 2, a / 2), (0, b)), ((-cc / 2, cc / 2), (b, b + h)))  # flange, then web

    def integ(g: sp.Expr) -> sp.Expr:
        """Integral of a polynomial g(x, y) over the two rectangles (exact, via antiderivatives)."""
        total = sp.S.Zero
        for (x0, x1), (y0, y1) in regions:
            gx = sp.Poly(g, x).integrate().as_expr()
            gx = gx.subs(x, x1) - gx.subs(x, x0)
            gy = sp.Poly(sp.expand(gx), y).integrate().as_expr()
            total += gy.subs(y, y1) - gy.subs(y, y0)
        return sp.expand(total)

    area = integ(sp.S.One)
    ybar = sp.cancel(integ(y) / area)
    Y = sp.Symbol("Y", real=True)  # the height of the axis, set to the centroid after integrating
    I_yy = sp.cancel(integ((y - Y) ** 2).subs(Y, ybar))  # centroidal axis parallel to the flange
    I_xx = integ(x**2)  # about the symmetry axis
    okx = sp.expand(I_xx - f["eq16x"]) == 0
    oky = sp.cancel(I_yy - f["eq16y"]) == 0
    c.add(
        "Eq16-Ix",
        "Eq. (16)",
        "I_x vs integral of x^2 over the T-section",
        tr.contact["eq16x"].latex,
        math.nan,
        math.nan,
        "m^4",
        "agrees" if okx else "differs",
        f"flange a x b on y in [0, b], web c x h on y in [b, b + h], both centred on x = 0: "
        f"integral of x^2 dA = {sp.sstr(I_xx)}; so Eq. (16)'s I_x is the second moment about "
        "the symmetry axis (the axis the flange width a is measured across)",
    )
    c.add(
        "Eq16-Iy",
        "Eq. (16)",
        "I_y vs integral of (y - ybar)^2 over the T-section",
        tr.contact["eq16y"].latex,
        math.nan,
        math.nan,
        "m^4",
        "agrees" if oky else "differs",
        f"ybar = {sp.sstr(ybar)}; the flange centroid is ybar - b/2 = "
        f"{sp.sstr(sp.factor(ybar - b / 2))} from it, as Eq. (16)'s parallel-axis terms have; "
        "the symbolic difference is 0"
        if oky
        else "the integral differs from Eq. (16)",
    )
    c.add(
        "Eq16-values",
        "Eq. (16) / Sec. 2.4",
        "I_x, I_y from the rail dimensions",
        f"{s24['Ix'].printed}; {s24['Iy'].printed}",
        math.nan,
        math.nan,
        "m^4",
        "not determined",
        "a, b, c and h are not given (Fig. 7 is missing), so I_x = 1.08e6 mm^4 and "
        "I_y = 7.51e6 mm^4 cannot be recomputed",
    )

    # ---- Table 1 and masses --------------------------------------------------------------------
    ma, mb = t1["m_a"].si, t1["m_b"].si
    m0 = float(_p(tr.m0_formula.rhs).subs({_c("m_a"): ma, _c("m_b"): mb}))
    c.add(
        "m0",
        "Table 1 note",
        "m0 = m_a + 4 m_b",
        s2["m0"].printed,
        s2["m0"].si,
        m0,
        "kg",
        "agrees" if m0 == s2["m0"].si else "differs",
        f"{ma:g} + 4 x {mb:g} kg",
    )
    ma_ours = s2["m_cabin_frame"].si + s2["half_load"].si
    c.add(
        "m_a",
        "Table 1 / Sec. 2",
        "m_a = cabin and frame + half the rated capacity",
        t1["m_a"].printed,
        ma,
        ma_ours,
        "kg",
        "agrees" if ma_ours == ma else "differs",
        f"{s2['m_cabin_frame'].si:g} + {s2['half_load'].si:g} kg",
    )
    half = s2["rated_capacity"].si / 2
    c.add(
        "half-load",
        "Sec. 2",
        "half of the rated capacity",
        s2["half_load"].printed,
        s2["half_load"].si,
        half,
        "kg",
        "agrees" if half == s2["half_load"].si else "differs",
        f"{s2['rated_capacity'].si:g} kg / 2",
    )
    cl = tr.claim("S34-load-mass")
    empty = s2["m_cabin_frame"].si + 4 * mb
    for key, load in (("m0_min", cl.value("load_min").si), ("m0_max", cl.value("load_max").si)):
        ours = empty + load
        c.add(
            f"load-{key}",
            "Sec. 3.4",
            f"m0 at a load of {load:g} kg",
            cl.value(key).printed,
            cl.value(key).si,
            ours,
            "kg",
            "agrees" if ours == cl.value(key).si else "differs",
            f"{s2['m_cabin_frame'].si:g} kg cabin and frame + 4 x {mb:g} kg shoe seats + "
            f"{load:g} kg",
            claim=cl.id,
        )
    spans = s23["brackets_per_rail"].si - 1
    c.add(
        "Delta_l",
        "Sec. 2.3",
        "bracket spacing = rail length / (brackets - 1)",
        s23["Delta_l"].printed,
        dl,
        s23["rail_length"].si / spans,
        "m",
        "agrees" if s23["rail_length"].si / spans == dl else "differs",
        f"{s23['rail_length'].si:g} m / {spans:g} spans; the cited standard asks for a spacing "
        f"'less than {s23['bracket_spacing_max'].si:g} m' and the rail uses exactly that",
    )

    # ---- Sec. 3.1: distribution modes (structural, exact in the linear model) -----------------
    _structural_rows(c, tr)

    # ---- Sec. 3.2 ------------------------------------------------------------------------------
    cl = tr.claim("S32-limit-amplitudes")
    lims = {
        k: cl.value(f"H_limit_{k}").si for k in ("sinusoidal", "triangular", "stepped", "pulsed")
    }
    worst = min(lims, key=lims.get)
    c.add(
        "S32-stepped-worst-printed",
        "Sec. 3.2",
        "excitation with the smallest printed limit amplitude",
        tr.claim("S32-stepped-worst").quote,
        math.nan,
        math.nan,
        "",
        verdicts.consistency(worst == "stepped").verdict,
        "smallest of " + ", ".join(f"{k} {v * 1e3:g} mm" for k, v in lims.items()) + f": {worst}",
        claim="S32-stepped-worst",
    )
    ar = tr.claim("S32-amplitude-range")
    lo, hi = ar.value("H_min").si, ar.value("H_max").si
    inside = all(lo <= v <= hi for v in lims.values())
    c.add(
        "S32-limits-in-range",
        "Sec. 3.2",
        "limit amplitudes inside the computed range of H",
        f"H = {ar.value('H_min').value:g}-{ar.value('H_max').value:g} mm",
        math.nan,
        math.nan,
        "m",
        verdicts.consistency(inside).verdict,
        f"all four limit amplitudes lie in [{lo * 1e3:g}, {hi * 1e3:g}] mm, so Fig. 10 can show "
        "where each line crosses 0.2 m/s²"
        if inside
        else "a limit amplitude lies outside the computed range of H",
        claim=cl.id,
    )
    a_lim = cl.value("a_limit").si
    per_mm = a_lim / lims["stepped"] * 1e-3
    c3 = tr.claim("S33-reaches-limit")
    c.add(
        "S32-vs-S33",
        "Secs. 3.2, 3.3",
        "stepped a_pp at H = 1 mm: 2.5 m/s (from Sec. 3.2) vs 3.75 m/s (Sec. 3.3)",
        c3.value("a_pp").printed,
        c3.value("a_pp").si,
        per_mm * c3.value("H").si * 1e3,
        "m/s²",
        verdicts.consistency(per_mm * c3.value("H").si * 1e3 < c3.value("a_pp").si).verdict,
        f"linear in H, Sec. 3.2's printed limit {lims['stepped'] * 1e3:g} mm at v0 = {v0:g} m/s "
        f"means {per_mm * 1e-3 * 1e3:.3g}"
        f" m/s² per mm: below the 0.20 m/s² Sec. 3.3 reaches at 3.75 m/s with 1 mm, as the "
        "increase with velocity requires",
        claim="S33-reaches-limit",
    )
    gb = tr.claim("S32-GB10058-limit")
    c.add(
        "GB10058",
        "Secs. 3.2, 3.3 / Ref. [1]",
        "horizontal acceleration limit (peak to peak)",
        gb.values[0].printed,
        gb.values[0].si,
        math.nan,
        "m/s²",
        "not determined",
        "an external standard (GB/T 10058-2009); the text gives only the citation; both "
        "sections print the same 0.2/0.20 m/s²",
        claim=gb.id,
    )

    # ---- Sec. 3.3: velocity -> frequency -------------------------------------------------------
    cl = tr.claim("S33-frequency-range")
    Tc = periods["T_c"]
    pairs = [
        (cl.value("v_min"), cl.value("f_min")),
        (cl.value("v_max"), cl.value("f_max")),
        (c3.value("v_0"), c3.value("f")),
    ]
    for vq, fq in pairs:
        f_dl = vq.si / dl
        tol = _tol(fq)
        c.add(
            f"S33-f-v{vq.value:g}-dl",
            "Sec. 3.3",
            f"stepped frequency at {vq.value:g} m/s as v0/Delta_l",
            fq.printed,
            fq.si,
            f_dl,
            "Hz",
            _agrees(fq.si, f_dl, tol),
            "f = v0/Delta_l (one step per bracket spacing) reproduces the printed frequency",
            claim=cl.id,
        )
        f_tc = float((1 / Tc).subs({_c("v_0"): vq.si, _c("Delta_l"): dl}))
        c.add(
            f"S33-f-v{vq.value:g}-Tc",
            "Sec. 3.3 / Eq. (7)",
            f"stepped frequency at {vq.value:g} m/s as 1/T_c",
            fq.printed,
            fq.si,
            f_tc,
            "Hz",
            "inconsistent",
            f"Eq. (7)'s period T_c = {sp.sstr(Tc)} gives f = v0/(4 Delta_l) = {f_tc:.4g} Hz: "
            f"{fq.si / f_tc:.3g} times less than printed",
            claim=cl.id,
        )

    # ---- Sec. 3.4: spacing -> phase ------------------------------------------------------------
    cl = tr.claim("S34-spacing-phase")
    for lam_name, lam in (("2*Delta_l", 2 * dl), ("4*Delta_l", 4 * dl), ("Delta_l", dl)):
        for lk, pk in (("L_min", "phase_min"), ("L_max", "phase_max")):
            L = cl.value(lk).si
            ph = 2 * math.pi * L / lam
            pq = cl.value(pk)
            tol = _tol(pq)
            if lam_name == "2*Delta_l":
                v = _agrees(pq.si, ph, tol)
                why = (
                    "lambda = 2 Delta_l = v0 T_a (the sinusoidal and pulsed period, one rail "
                    "length) reproduces the printed phase"
                )
            else:
                v = "inconsistent" if abs(pq.si - ph) > tol else "agrees"
                why = {
                    "4*Delta_l": "lambda = 4 Delta_l = v0 T_c, the period of Eq. (7)'s stepped "
                    "excitation that Sec. 3.4 analyses",
                    "Delta_l": "lambda = Delta_l, the stepped period implied by Sec. 3.3's "
                    "frequency mapping",
                }[lam_name]
            c.add(
                f"S34-phase-{lk}-{lam_name}",
                "Sec. 3.4",
                f"phase difference at L = {L:g} m with lambda = {lam_name}",
                pq.printed,
                pq.si,
                ph,
                "rad",
                v,
                f"2 pi L/lambda = {ph / math.pi:.3g}π; {why}",
                claim=cl.id,
            )
    L0 = l1 + l2
    c.add(
        "S34-phase-table1",
        "Sec. 3.4 / Table 1",
        "phase difference at Table 1's L = l1 + l2",
        "1.3π-2.0π",
        math.nan,
        2 * math.pi * L0 / (2 * dl),
        "rad",
        "computed",
        f"L = {L0:g} m, lambda = 2 Delta_l: {2 * L0 / (2 * dl):.3g}π = 2 pi t0/T_a, inside the "
        "printed range",
    )

    # ---- Sec. 3.5: units -----------------------------------------------------------------------
    ce = tr.claim("S35-experiment-stiffness")
    cc_ = tr.claim("S35-experiment-caption")
    kr = tr.claim("S35-k2-range")
    k2 = t1["k2"]
    k2_in = kr.value("k2_min").si <= k2.si <= kr.value("k2_max").si
    c.add(
        "S35-k2-table1",
        "Sec. 3.5 / Table 1",
        "Table 1's k2 within the computed range",
        k2.printed,
        kr.value("k2_max").si,
        k2.si,
        "N/m",
        "agrees" if k2_in else "inconsistent",
        f"k2 = {k2.value:g} N/mm is "
        f"{'the upper end' if k2.si == kr.value('k2_max').si else 'inside'}"
        f" of {kr.value('k2_min').value:g}-{kr.value('k2_max').value:g} N/mm ('paper' is the "
        "range's upper end)"
        if k2_in
        else "Table 1's k2 is outside the range",
        claim=kr.id,
    )
    for qe, qc in zip(ce.values, cc_.values, strict=True):
        inside = kr.value("k2_min").si <= qc.si <= kr.value("k2_max").si
        c.add(
            f"S35-units-{qe.symbol}",
            "Sec. 3.5 / Fig. 15",
            f"experimental k2 ({qe.value:g})",
            f"{qe.value:g} {qe.unit} (text) vs {qc.printed} (Fig. 15)",
            qe.si,
            qc.si,
            "N/m",
            "inconsistent" if qe.si != qc.si else "agrees",
            f"the text prints N/m, Fig. 15's caption and the computed range "
            f"{kr.value('k2_min').value:g}-{kr.value('k2_max').value:g} N/mm use N/mm: a units "
            f"typo (factor {qc.si / qe.si:g}); read as N/mm the value is "
            + ("inside" if inside else "outside")
            + " the computed range",
            claim=ce.id,
        )

    # ---- claims only a simulation (or data the text lacks) can check ---------------------------
    for cl in tr.claims:
        if cl.needs_simulation:
            vals = ", ".join(f"{q.symbol} = {q.value:g} {q.unit}" for q in cl.values)
            single = cl.kind == "result" and len(cl.values) == 1
            c.add(
                f"sim-{cl.id}",
                cl.section + (f" / {cl.figure}" if cl.figure else ""),
                f"{cl.kind}: {cl.id}",
                cl.quote,
                cl.values[0].si if single else math.nan,
                math.nan,
                cl.values[0].si_unit if single else "",
                "not determined",
                "needs a simulation of the model (compared by the report)"
                + (f"; printed values: {vals}" if vals else "")
                + (f"; {cl.note}" if cl.note else ""),
                claim=cl.id,
                needs_simulation=True,
            )

    df = pd.DataFrame(c.recs, columns=list(CLAIM_COLUMNS))
    return df


def _structural_rows(c: _Claims, tr: _paper.Transcription) -> None:
    """Sec. 3.1 and 3.2 claims that follow exactly from the linear model's structure."""
    eqs = [sp.expand(e) for e in linear_equations()]
    x_, th, x1, x2, x3, x4 = q
    xd, thd, x1d, x2d, x3d, x4d = qd
    xdd, thdd, x1dd, x2dd, x3dd, x4dd = qdd
    u1, u2, u3, u4 = u
    u1d, u2d, u3d, u4d = ud
    # symmetrical: u3 = -u1, u4 = -u2 admits x = theta = 0, x3 = -x1, x4 = -x2
    sym = {
        x_: 0,
        th: 0,
        xd: 0,
        thd: 0,
        xdd: 0,
        thdd: 0,
        x3: -x1,
        x4: -x2,
        x3d: -x1d,
        x4d: -x2d,
        x3dd: -x1dd,
        x4dd: -x2dd,
        u3: -u1,
        u4: -u2,
        u3d: -u1d,
        u4d: -u2d,
    }
    r = [sp.expand(e.xreplace(sym)) for e in eqs]
    ok_sym = r[0] == 0 and r[1] == 0 and sp.expand(r[4] + r[2]) == 0 and sp.expand(r[5] + r[3]) == 0
    c.add(
        "S31-symmetric-structure",
        "Sec. 3.1 / Eq. (18)",
        "symmetrical mode: cabin at rest",
        tr.claim("S31-symmetric-zero").quote,
        0.0,
        0.0,
        "m/s²",
        "agrees" if ok_sym else "differs",
        "with u3 = -u1, u4 = -u2 the derived equations admit x = theta = 0, x3 = -x1, x4 = -x2 "
        "for any u1, u2 (the cabin rows vanish, rollers 3, 4 mirror 1, 2): exact, so the "
        "cabin acceleration is zero (Fig. 8 is compared by the report)",
        claim="S31-symmetric-zero",
    )
    # parallel = 2 x unilateral: the model is invariant under swapping the sides (1<->3, 2<->4)
    swap = {
        x1: x3,
        x3: x1,
        x2: x4,
        x4: x2,
        x1d: x3d,
        x3d: x1d,
        x2d: x4d,
        x4d: x2d,
        x1dd: x3dd,
        x3dd: x1dd,
        x2dd: x4dd,
        x4dd: x2dd,
        u1: u3,
        u3: u1,
        u2: u4,
        u4: u2,
        u1d: u3d,
        u3d: u1d,
        u2d: u4d,
        u4d: u2d,
    }
    s = [sp.expand(e.xreplace(swap)) for e in eqs]
    ok_par = (
        s[0] == eqs[0]
        and s[1] == eqs[1]
        and s[2] == eqs[4]
        and s[4] == eqs[2]
        and s[3] == eqs[5]
        and s[5] == eqs[3]
    )
    lin = all(sp.Poly(e, *BASIS).total_degree() == 1 for e in eqs)
    c.add(
        "S31-parallel-structure",
        "Sec. 3.1 / Eq. (17)",
        "parallel mode = 2 x unilateral",
        tr.claim("S31-parallel-twice").quote,
        2.0,
        2.0 if ok_par and lin else math.nan,
        "1",
        "agrees" if ok_par and lin else "differs",
        "the derived equations are linear and map onto themselves when the sides are swapped "
        "(1<->3, 2<->4), so the cabin's response to (u1, u2, u1, u2) is twice its response to "
        "(u1, u2, 0, 0): exact (Fig. 8 is compared by the report)",
        claim="S31-parallel-twice",
    )
    c.add(
        "S31-superposition-structure",
        "Sec. 3.1",
        "both rails' errors superpose on one side",
        tr.claim("S31-superposition").quote,
        math.nan,
        math.nan,
        "",
        "agrees" if ok_par and lin else "differs",
        "linearity and the side symmetry make the cabin response to (u1, u2, u3, u4) equal to "
        "that to (u1 + u3, u2 + u4, 0, 0): the amplitude H is the sum of both sides' deviations",
        claim="S31-superposition",
    )
    c.add(
        "S32-linear-structure",
        "Sec. 3.2",
        "peak-to-peak acceleration linear in H",
        tr.claim("S32-linear").quote,
        math.nan,
        math.nan,
        "",
        "agrees" if lin else "differs",
        "the derived equations are linear in (P, u) and every excitation of Eqs. (5)-(8) is H "
        "times a shape, so the response and its peak-to-peak value are proportional to H: exact "
        "in the linear model (Fig. 10 is compared by the report)",
        claim="S32-linear",
    )


# --------------------------------------------------------------------------------------------------
# Output
# --------------------------------------------------------------------------------------------------


#: Columns whose cells are formulas, set as inline code in Markdown.
CODE_COLUMNS: tuple[str, ...] = ("printed", "derived")


def _cell(v: object, code: bool = False) -> str:
    """One Markdown table cell: pipes escaped, one line, floats to 6 digits, NaN empty."""
    if isinstance(v, float):
        return "" if math.isnan(v) else f"{v:.6g}"
    text = str(v).replace("\r", " ").replace("\n", " ")
    if not text:
        return ""
    if code:
        return "`" + text.replace("`", "'").replace("|", "\\|") + "`"
    return text.replace("\\", "\\\\").replace("|", "\\|").replace("*", "\\*")


def markdown_table(df: pd.DataFrame, code_columns: Sequence[str] = CODE_COLUMNS) -> str:
    """A GitHub-flavoured Markdown table of ``df``.

    Parameters
    ----------
    df : pandas.DataFrame
        The table.
    code_columns : sequence of str
        Columns set as inline code (formulas); in the others ``*`` and ``\\`` are escaped.
        Pipes are escaped everywhere.
    """
    cols = list(df.columns)
    code = [c in code_columns for c in cols]
    lines = ["| " + " | ".join(cols) + " |", "|" + "|".join("---" for _ in cols) + "|"]
    for rec in df.itertuples(index=False):
        cells = (_cell(v, k) for v, k in zip(rec, code, strict=True))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def to_markdown(equations: pd.DataFrame | None = None, claims: pd.DataFrame | None = None) -> str:
    """Both audit tables as Markdown (computed if not given)."""
    eq = equations if equations is not None else equation_audit()
    cl = claims if claims is not None else claims_audit()
    return (
        "## Equation audit\n\n" + markdown_table(eq) + "\n## Claims audit\n\n" + markdown_table(cl)
    )


def _write_atomic(path: Path, data: bytes) -> None:
    """Write ``data`` to a temporary file next to ``path``, then rename it over ``path``."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        with open(tmp, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def _csv_bytes(df: pd.DataFrame) -> bytes:
    return df.to_csv(index=False, lineterminator="\n", float_format="%.10g").encode("utf-8")


def write_tables(
    outdir: str | os.PathLike[str] = "build/tables",
    transcription: _paper.Transcription | None = None,
    equations: pd.DataFrame | None = None,
    claims: pd.DataFrame | None = None,
) -> dict[str, Path]:
    """Write ``audit_equations.csv`` and ``audit_claims.csv`` to ``outdir`` atomically.

    The bytes are deterministic (fixed column order, ``\\n`` line ends, 10 significant digits).
    ``equations`` and ``claims`` are tables already computed by :func:`equation_audit` and
    :func:`claims_audit` (computed here when not given).

    Returns
    -------
    dict
        ``{"equations": path, "claims": path}``.
    """
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    paths = {"equations": out / "audit_equations.csv", "claims": out / "audit_claims.csv"}
    if equations is None:
        equations = equation_audit(transcription)
    if claims is None:
        claims = claims_audit(transcription)
    _write_atomic(paths["equations"], _csv_bytes(equations))
    _write_atomic(paths["claims"], _csv_bytes(claims))
    return paths


if __name__ == "__main__":  # pragma: no cover
    written = write_tables(sys.argv[1] if len(sys.argv) > 1 else "build/tables")
    for kind, p in written.items():
        print(f"wrote {kind}: {p}")
