"""Merge the data files into ``results.json``: every number the report states, in one place.

``python -m elevib.reports.results --out DIR [--params FILE] [--audit DIR]`` reads
``DIR/data/*.json``
(written by :mod:`reports.compute`), the audit tables and the derivation documents, and writes
``DIR/results.json``.  The templates read only that file.

Top-level keys of ``results.json``
----------------------------------
``meta``
    ``params_file``, ``params_label``, ``settings`` (the defaults of :class:`sim.run.Settings`),
    ``paper`` (citation), ``version``.
``table1``, ``contact``, ``fig8`` ... ``fig14``, ``modes``, ``frf``, ``hypotheses``
    The data files of :mod:`reports.compute`, verbatim (long arrays included).
``derivation``
    LaTeX and MathML of the derivation (:mod:`reports.derivation_doc`).
``audit``
    ``equations`` and ``claims``: the audit tables of :mod:`derivation.audit` as records, and
    ``summary`` (count of each verdict).
``headline``
    One row per claim of :data:`derivation.paper.CLAIMS` (several rows for claims with several
    numbers): ``claim_id``, ``section``, ``figure``, ``quantity``, ``paper``, ``ours``, ``unit``,
    ``ratio`` (ours / paper, null where not a number), ``verdict`` (one of :data:`VERDICTS`),
    ``note``.
``claims``
    The transcribed claims of the paper: ``id``, ``section``, ``figure``, ``quote``, ``kind``,
    ``needs_simulation`` (to quote the paper beside each figure).
``best_hypothesis``
    The hypothesis whose four limit amplitudes are closest to the paper's (RMS of log ratios),
    with that score for every hypothesis (``printed:<id>`` for the printed-equation variants of
    ``printed``), ``best_factor`` (exp of the best score: the typical factor off) and ``paper``;
    ``pair_scores``, ``best_pair``, ``best_pair_factor``, ``n_pairs`` for the pairs of readings.
``figures``
    ``{name: {"png": ..., "svg": ...}}`` relative to the report folder.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from elevib.reports.io import read_json, write_json

VERDICTS = ("agrees", "close", "differs", "not reproducible", "input", "not a number")
#: Relative tolerance for "agrees", and for "close".
AGREE, CLOSE = 0.05, 0.15
FIGURES = (
    "fig6",
    "fig8",
    "fig9",
    "fig10",
    "fig11",
    "fig12",
    "fig13",
    "fig14",
    "modes",
    "frf",
    "liftoff",
)
DATA = (
    "table1",
    "contact",
    "fig8",
    "fig9",
    "fig10",
    "fig11",
    "fig12",
    "fig13",
    "fig14",
    "modes",
    "frf",
    "hypotheses",
    "printed",
)
MODELS = ("sinusoidal", "triangular", "stepped", "pulsed")


def numeric_verdict(paper: float, ours: float, about: bool = False) -> tuple[str, float | None]:
    """Verdict of a number: within 5 % agrees (10 % for an "about"), within 15 % close."""
    if ours is None or paper is None or not math.isfinite(ours):
        return "not a number", None
    if paper == 0:
        return ("agrees" if abs(ours) < 1e-9 else "differs"), None
    ratio = ours / paper
    tol = 0.10 if about else AGREE
    if abs(ratio - 1) <= tol:
        return "agrees", ratio
    if abs(ratio - 1) <= CLOSE:
        return "close", ratio
    return "differs", ratio


def _row(claim, quantity, paper, ours, unit, verdict=None, note="", about=False):
    if verdict is None:
        verdict, ratio = numeric_verdict(paper, ours, about)
    else:
        ratio = (
            (ours / paper)
            if isinstance(ours, float) and isinstance(paper, float) and paper not in (0.0,)
            else None
        )
    return {
        "claim_id": claim.id,
        "section": claim.section,
        "figure": claim.figure,
        "quantity": quantity,
        "paper": paper,
        "ours": ours,
        "unit": unit,
        "ratio": ratio,
        "verdict": verdict,
        "note": note,
    }


def _trend_row(claim, quantity, paper_trend, ours_trend, note=""):
    verdict = "agrees" if ours_trend == paper_trend else "differs"
    return _row(claim, quantity, paper_trend, ours_trend, "", verdict=verdict, note=note)


def headline(r: dict, params) -> list[dict]:
    """The headline table: a row (or rows) for every claim of the transcription."""
    from elevib.derivation.paper import CLAIMS
    from elevib.reports.compute import rail_deflections_at

    rows: list[dict] = []
    c = r["contact"]
    f10, f11, f12, f13, f14 = (r[k] for k in ("fig10", "fig11", "fig12", "fig13", "fig14"))
    for cl in CLAIMS:
        v = {q.symbol: q for q in cl.values}
        if cl.id == "S24-preload":
            rows.append(
                _row(
                    cl,
                    "contact force at radial strain 0.1",
                    v["F_r"].value,
                    c["preload_N"],
                    "N",
                    about=True,
                    note=f"Eqs. 12-14 at strain {c['strain_limit']:g}: "
                    f"deformation {c['deformation_at_limit_mm']:.3g} mm",
                )
            )
        elif cl.id == "S24-FEM":
            rows.append(
                _row(
                    cl,
                    "FEM contact-force curve (Abaqus)",
                    "curve",
                    "not available",
                    "",
                    verdict="not reproducible",
                    note="the FEM model and its curve are not in the paper's text",
                )
            )
        elif cl.id == "S24-deflections":
            w = rail_deflections_at(params, v["F_r"].si)
            for key, sym in (("wx_mm", "w_x"), ("wy_mm", "w_y")):
                rows.append(
                    _row(
                        cl,
                        f"{sym} from Eq. (15) at the paper's {v['F_r'].value:g} N",
                        v[sym].value,
                        w[key],
                        "mm",
                        note=f"at our preload {c['preload_N']:.0f} N: {c[key]:.3g} mm",
                    )
                )
        elif cl.id == "S31-symmetric-zero":
            ratio = r["fig8"]["max_abs_symmetrical"] / r["fig8"]["max_abs_unilateral"]
            rows.append(
                _row(
                    cl,
                    "max |a| symmetrical / max |a| unilateral",
                    0.0,
                    ratio,
                    "",
                    verdict="agrees" if ratio < 1e-9 else "differs",
                )
            )
        elif cl.id == "S31-parallel-twice":
            rows.append(
                _row(
                    cl,
                    "max peak-to-peak parallel / unilateral",
                    2.0,
                    r["fig8"]["ratio_parallel_unilateral"],
                    "",
                )
            )
        elif cl.id == "S31-superposition":
            err = r["fig8"]["superposition_error"]
            rows.append(
                _row(
                    cl,
                    "max |a(H both rails) - a(2H one rail)| / max |a|",
                    0.0,
                    err,
                    "",
                    verdict="agrees" if err < 1e-9 else "differs",
                    note="exact for the cabin: left and right shoes share attachment "
                    "points and stiffnesses",
                )
            )
        elif cl.id == "S32-linear":
            dev = f10["max_deviation_from_linear"]
            rows.append(
                _row(
                    cl,
                    "largest deviation from proportionality (relative)",
                    0.0,
                    dev,
                    "",
                    verdict="agrees" if dev < 1e-6 else "differs",
                )
            )
        elif cl.id == "S32-limit-amplitudes":
            for m in MODELS:
                rows.append(
                    _row(
                        cl,
                        f"limit amplitude, {m}",
                        v[f"H_limit_{m}"].value,
                        f10["crossing_linear_mm"][m],
                        "mm",
                        note=f"{f10['per_mm'][m]:.4g} m/s² per mm, {f10['distribution']}",
                    )
                )
        elif cl.id == "S32-stepped-worst":
            rows.append(
                _row(
                    cl,
                    "rail model with the lowest limit amplitude",
                    "stepped",
                    f10["worst"],
                    "",
                    verdict="agrees" if f10["worst"] == "stepped" else "differs",
                    note="limit amplitudes: "
                    + ", ".join(f"{m} {f10['crossing_linear_mm'][m]:.2f} mm" for m in MODELS),
                )
            )
        elif cl.id == "S33-frequency-range":
            fr = f11["frequency_hz"]
            rows.append(
                _row(
                    cl,
                    "stepped frequency at 3.25 m/s (Eq. 7 period)",
                    v["f_min"].value,
                    fr[0],
                    "Hz",
                    note=f"Eq. (7)'s period {f11['period_m']:g} m; f = v0/delta_l "
                    f"would give {f11['frequency_text_hz'][0]:.3g} Hz",
                )
            )
            rows.append(
                _row(
                    cl, "stepped frequency at 5 m/s (Eq. 7 period)", v["f_max"].value, fr[-1], "Hz"
                )
            )
        elif cl.id == "S33-increase":
            rows.append(
                _trend_row(
                    cl,
                    "trend with velocity (Fig. 11)",
                    "increasing",
                    f11["trend"],
                    note=f"local maxima at {f11['extrema']['maxima']} m/s",
                )
            )
        elif cl.id == "S33-reaches-limit":
            vel = f11["crossing_velocity"]
            if f11["above_at_start"]:
                rows.append(
                    _row(
                        cl,
                        "velocity at which 0.20 m/s² is reached",
                        v["v_0"].value,
                        f"< {f11['velocity'][0]:g}",
                        "m/s",
                        verdict="differs",
                        note="already above the limit at the lowest velocity "
                        f"({f11['pp'][0]:.3f} m/s² at {f11['velocity'][0]} m/s)",
                    )
                )
            else:
                rows.append(
                    _row(cl, "velocity at which 0.20 m/s² is reached", v["v_0"].value, vel, "m/s")
                )
            f_at = (
                f"< {f11['frequency_hz'][0]:.3g}"
                if f11["above_at_start"]
                else float(np.interp(vel, f11["velocity"], f11["frequency_hz"]))
                if vel is not None
                else None
            )
            rows.append(
                _row(
                    cl,
                    "stepped frequency at which 0.20 m/s² is reached",
                    v["f"].value,
                    f_at,
                    "Hz",
                    verdict="differs" if isinstance(f_at, str) or f_at is None else None,
                    note=f"our stepped period {f11['period_m']:g} m (Eq. 7); the paper's"
                    " f = v0/delta_l maps 3.75 m/s to 1.5 Hz",
                )
            )
        elif cl.id == "S34-load-mass":
            rows.append(_row(cl, "m0 at no load", v["m0_min"].value, f12["m0_kg"][0], "kg"))
            rows.append(_row(cl, "m0 at rated load", v["m0_max"].value, f12["m0_kg"][-1], "kg"))
        elif cl.id == "S34-load-decrease":
            rows.append(
                _trend_row(
                    cl,
                    "trend with load (Fig. 12)",
                    "decreasing",
                    f12["trend"],
                    note=f"largest at {f12['argmax_load']:g} kg",
                )
            )
        elif cl.id == "S34-spacing-phase":
            rows.append(
                _row(
                    cl,
                    "phase difference at L = 3.2 m (stepped period)",
                    v["phase_min"].value,
                    f13["phase_pi"][0],
                    "π rad",
                    note=f"stepped period {f13['period_m']:g} m; a 5 m period gives "
                    f"{2 * 3.2 / 5:.2f} pi",
                )
            )
            rows.append(
                _row(
                    cl,
                    "phase difference at L = 5.0 m (stepped period)",
                    v["phase_max"].value,
                    f13["phase_pi"][-1],
                    "π rad",
                )
            )
        elif cl.id == "S34-spacing-trend":
            rows.append(
                _row(
                    cl,
                    "spacing of the largest response",
                    v["L_peak"].value,
                    f13["argmax_m"],
                    "m",
                    note=f"local maxima at {f13['extrema']['maxima']} m",
                )
            )
            lo, hi = v["L_min_lo"].value, v["L_min_hi"].value
            rows.append(
                _row(
                    cl,
                    "spacing of the smallest response",
                    (lo + hi) / 2,
                    f13["argmin_m"],
                    "m",
                    note=f"paper {lo:g}-{hi:g} m; our local minima at {f13['extrema']['minima']} m",
                )
            )
        elif cl.id == "S35-trend":
            for m in MODELS:
                want = "non-monotonic" if m == "stepped" else "increasing"
                rows.append(
                    _trend_row(
                        cl,
                        f"trend with k2, {m} (Fig. 14)",
                        want,
                        f14["trend"][m],
                        note="paper: increases generally, stepped fluctuates",
                    )
                )
        elif cl.kind in ("input", "reference"):
            rows.append(
                _row(
                    cl,
                    "used as input",
                    ", ".join(f"{q.symbol} = {q.value:g} {q.unit}" for q in cl.values) or "-",
                    "same",
                    "",
                    verdict="input",
                )
            )
        elif cl.id.startswith("S35-experiment"):
            rows.append(
                _row(
                    cl,
                    "experiment (EVA-625 measurements)",
                    ", ".join(f"{q.value:g} {q.unit}" for q in cl.values) or "-",
                    "not simulated",
                    "",
                    verdict="not reproducible",
                    note="measured data are not in the text"
                    + (
                        "; the units N/m are a typo for N/mm (see the claims audit)"
                        if cl.id == "S35-experiment-stiffness"
                        else ""
                    ),
                )
            )
        else:
            rows.append(
                _row(
                    cl,
                    cl.kind,
                    "-",
                    "see audit",
                    "",
                    verdict="not a number",
                    note="checked in the claims audit",
                )
            )
    return rows


def hypothesis_scores(r: dict) -> dict:
    """RMS of ln(ours / paper) over the four limit amplitudes, for each hypothesis."""
    from elevib.derivation.paper import CLAIMS_BY_ID

    paper = {m: CLAIMS_BY_ID["S32-limit-amplitudes"].value(f"H_limit_{m}").value for m in MODELS}
    scores = {}
    candidates = list(r["hypotheses"]["hypotheses"])
    candidates += [
        v | {"id": f"printed:{v['id']}"}
        for v in r["printed"]["variants"]
        if v["thresholds_mm"] is not None
    ]
    for h in candidates:
        logs = [math.log(h["thresholds_mm"][m] / paper[m]) for m in MODELS]
        scores[h["id"]] = float(np.sqrt(np.mean(np.square(logs))))
    best = min(scores, key=scores.get)
    pair_scores = {}
    for h in r["hypotheses"].get("pairs", []):
        logs = [math.log(h["thresholds_mm"][m] / paper[m]) for m in MODELS]
        pair_scores[h["id"]] = float(np.sqrt(np.mean(np.square(logs))))
    best_pair = min(pair_scores, key=pair_scores.get) if pair_scores else None
    return {
        "scores": scores,
        "best": best,
        "best_factor": math.exp(scores[best]),
        "paper": paper,
        "pair_scores": pair_scores,
        "best_pair": best_pair,
        "best_pair_factor": math.exp(pair_scores[best_pair]) if best_pair else None,
        "n_pairs": len(pair_scores),
    }


def _claims() -> list[dict]:
    """The transcribed claims (id, section, figure, quote, kind) for the figure captions."""
    from elevib.derivation.paper import CLAIMS

    return [
        {
            "id": c.id,
            "section": c.section,
            "figure": c.figure,
            "quote": c.quote,
            "kind": c.kind,
            "needs_simulation": c.needs_simulation,
        }
        for c in CLAIMS
    ]


def _audit_records(audit_dir: Path) -> dict:
    import pandas as pd

    out = {}
    for name in ("equations", "claims"):
        f = audit_dir / f"audit_{name}.csv"
        df = pd.read_csv(f, keep_default_na=False, dtype=str)
        out[name] = df.to_dict(orient="records")
    summary = {}
    for name, recs in out.items():
        counts: dict[str, int] = {}
        for rec in recs:
            counts[rec.get("verdict", "")] = counts.get(rec.get("verdict", ""), 0) + 1
        summary[name] = dict(sorted(counts.items()))
    out["summary"] = summary
    return out


def build(out_dir: Path, params_file: str | None, audit_dir: Path) -> Path:
    """Assemble ``results.json`` in ``out_dir``."""
    from elevib.sim.params import load_parameters
    from elevib.sim.run import Settings

    params = load_parameters(params_file)
    r: dict = {k: read_json(out_dir / "data" / f"{k}.json") for k in DATA}
    deriv = out_dir / "data" / "derivation.json"
    r["derivation"] = read_json(deriv) if deriv.exists() else {}
    r["audit"] = _audit_records(audit_dir)
    r["headline"] = headline(r, params)
    r["claims"] = _claims()
    r["best_hypothesis"] = hypothesis_scores(r)
    from elevib.reports import contact_results

    r["tyre_contact"] = contact_results.section(contact_results.load(out_dir / "data"))
    r["figures"] = {f: {"png": f"figures/{f}.png", "svg": f"figures/{f}.svg"} for f in FIGURES}
    s = Settings()
    r["meta"] = {
        "params_file": params_file or "sim/data/table1.toml (Table 1)",
        "params_label": Path(params_file).stem if params_file else "table1",
        "settings": {k: getattr(s, k) for k in Settings.field_names()},
        "paper": "D. Song, P. Zhang, Y. Wang, C. Du, X. Lu, K. Liu, Horizontal dynamic modeling "
        "and vibration characteristic analysis for nonlinear coupling systems of "
        "high-speed elevators and guide rails, J. Mech. Sci. Technol. 37 (2) (2023) "
        "643-653, doi:10.1007/s12206-023-0109-2",
        "version": _version(),
    }
    return write_json(out_dir / "results.json", r)


def _version() -> str:
    try:
        from importlib.metadata import version

        return version("elevib")
    except Exception:  # pragma: no cover - not installed
        return "unknown"


def main(argv: list[str] | None = None) -> int:
    """``python -m elevib.reports.results --out DIR [--params FILE] [--audit DIR]``."""
    ap = argparse.ArgumentParser(prog="python -m elevib.reports.results", description=__doc__)
    ap.add_argument("--out", default="build/report")
    ap.add_argument("--params", default=None)
    ap.add_argument("--audit", default="build/tables")
    args = ap.parse_args(argv)
    build(Path(args.out), args.params, Path(args.audit))
    return 0


if __name__ == "__main__":
    sys.exit(main())
