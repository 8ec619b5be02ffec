"""Compute the numbers behind each figure and table of the report, one data file per target.

``python -m elevib.reports.data.compute NAME --params FILE --out DIR`` writes
``DIR/data/NAME.json`` (and, for
time series, ``DIR/data/NAME_series.csv``).  ``NAME`` is one of :data:`TARGETS`.  Every number
here is computed from the model; the paper's values are only read (from
:mod:`derivation.paper`, by :mod:`reports.results.merge`) to be compared against.

Data-file keys are documented on each ``compute_*`` function.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np

from elevib.reports.data.sweep_ranges import (
    AMPLITUDES_MM,
    DISTRIBUTION,
    K2_VALUES,
    LOADS,
    SPACINGS,
    VELOCITIES,
)
from elevib.reports.io import write_csv, write_json
from elevib.sim.cases import run as cases
from elevib.sim.cases.run import EXCITATIONS, Settings, metric, response
from elevib.sim.contact import contact as ct
from elevib.sim.engines.dispatch import Batch, responses
from elevib.sim.engines.solver import time_grid
from elevib.sim.model.estimates import estimates
from elevib.sim.model.params import SPECS, Parameters, load_parameters, load_run_settings
from elevib.sim.names import DISTRIBUTIONS
from elevib.sim.rails.excitation import DEFAULT_PERIODS
from elevib.sim.readings.metrics import LIMIT
from elevib.sim.studies import curves
from elevib.sim.studies.curves import crossing_by_interpolation
from elevib.sim.studies.sweep import sweep_array, sweep_arrays


def describe_curve(x: np.ndarray, y: np.ndarray) -> dict:
    """What a sweep says, by the rules of :mod:`elevib.sim.studies.curves` (one noise floor).

    Keys: ``trend``, ``extrema`` (prominent interior ``maxima`` and ``minima``), ``maximum`` and
    ``minimum`` (:func:`~elevib.sim.studies.curves.optimum`: position, value, edge and single-sample
    flags), ``coverage`` (share of the swept range over which each trend holds), ``noise``.
    """
    return curves.describe(x, y)


def compute_table1(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """Keys: ``rows`` [{section, key, value, unit, doc}] in the paper's units; ``m0_kg``."""
    paper_units = p.to_paper_units()
    rows = [
        {
            "section": sp.section,
            "key": sp.key,
            "value": paper_units[sp.section][sp.key],
            "unit": sp.unit,
            "doc": sp.doc,
        }
        for sp in SPECS
    ]
    return {"rows": rows, "m0_kg": p.m0, "L_m": p.L, "t0_s": p.t0}


def compute_contact(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """Fig. 6 and Eqs. (9)-(15).

    Keys: ``curve`` {deformation_mm, force_N} (Eqs. 12-14 up to 1.5x the strain limit),
    ``strain_limit``, ``deformation_at_limit_mm``, ``preload_N`` (force at the strain limit),
    ``tangent_N_per_mm``, ``secant_N_per_mm``, ``half_width_mm`` (Hertz, Eq. 11),
    ``geometric_half_width_mm`` (Eq. 13's edge), ``wx_mm``, ``wy_mm`` (Eq. 15 at that preload),
    ``k1_N_per_mm`` (Table 1, for comparison).
    """
    rr = ct.roller_rail(p)
    dx_lim = float(ct.deformation_at_strain(rr, p.strain_limit))
    dx = np.linspace(0.0, min(1.5 * dx_lim, 0.999 * (p.r0 - p.r1)), 121)
    force = np.asarray(ct.contact_force(rr, dx))
    f_lim = float(ct.preload_at_strain(rr, p.strain_limit))
    k = ct.contact_stiffness(rr, dx_lim)
    return {
        "curve": {"deformation_mm": dx * 1e3, "force_N": force},
        "strain_limit": p.strain_limit,
        "deformation_at_limit_mm": dx_lim * 1e3,
        "preload_N": f_lim,
        "tangent_N_per_mm": float(k.tangent) * 1e-3,
        "secant_N_per_mm": float(k.secant) * 1e-3,
        "half_width_mm": float(ct.half_width(rr, f_lim)) * 1e3,
        "geometric_half_width_mm": float(ct.geometric_half_width(rr, dx_lim)) * 1e3,
        "max_stress_MPa": float(ct.max_stress(rr, f_lim)) * 1e-6,
        "wx_mm": float(ct.rail_deflection(f_lim, p.delta_l, p.E2, p.Ix)) * 1e3,
        "wy_mm": float(ct.rail_deflection(f_lim, p.delta_l, p.E2, p.Iy)) * 1e3,
        "k1_N_per_mm": p.k1 * 1e-3,
    }


def compute_fig8(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """Sinusoidal rail, H = [run] amplitude, the three distributions.

    Keys: ``pp`` {distribution: metric [m/s^2]}, ``ratio_parallel_unilateral``,
    ``max_abs_symmetrical``; series CSV columns ``t``, one per distribution.
    """
    series = {} if series is None else series
    pp, ys = {}, {}
    for d in DISTRIBUTIONS:
        y = response(p, "sinusoidal", d, p.amplitude, s)["a_h"]
        ys[d] = y
        pp[d] = metric(y, s)
    series["t"] = np.arange(ys["parallel"].size) / s.fs
    series.update(ys)
    # Sec. 3.1: both rails' errors may be superposed onto one rail (the other one ideal).
    # (The model is linear in H: twice the response at H is the response at 2 H, and stays
    # inside the amplitude range at any H the file may give.)
    one_side_2h = 2.0 * response(p, "sinusoidal", "unilateral", p.amplitude, s)["a_h"]
    superposed = float(
        np.max(np.abs(one_side_2h - ys["parallel"])) / np.max(np.abs(ys["parallel"]))
    )
    return {
        "pp": pp,
        "ratio_parallel_unilateral": pp["parallel"] / pp["unilateral"],
        "superposition_error": superposed,
        "v0": p.v0,
        "H_mm": p.amplitude * 1e3,
        "max_abs_symmetrical": float(np.max(np.abs(ys["symmetrical"]))),
        "max_abs_unilateral": float(np.max(np.abs(ys["unilateral"]))),
        "symmetrical_over_unilateral": float(
            np.max(np.abs(ys["symmetrical"])) / np.max(np.abs(ys["unilateral"]))
        ),
    }


def compute_fig9(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """Each rail model at H = 1.0-3.5 mm (step 0.5).

    The model is linear in ``H`` (the rails are ``H`` times a shape, the start state is linear
    in the rails): a weighted batch a rail model, its basis the rails at 1 mm, its weights ``H /
    1 mm`` (the superposition backend, by the single-case call's ``lapack``: the same record as
    a run at ``H`` to round-off; ``tests/test_report_data.py`` compares with direct runs).

    Keys: ``amplitudes_mm``, ``pp`` {model: [metric per amplitude]}; series columns ``t`` and
    ``<model>_H<h>`` (e.g. ``stepped_H1.5``).
    """
    series, out, amps = {} if series is None else series, {}, [1.0, 1.5, 2.0, 2.5, 3.0, 3.5]
    system, t, weights = cases.case_system(p, s), time_grid(s.duration, s.fs), np.c_[amps]
    for ex in EXCITATIONS:
        cases.check_case(ex, DISTRIBUTION, 1e-3)
        cases.check_budget(p, ex, s, len(amps))
        u, sampled = cases.case_inputs(p, ex, DISTRIBUTION, 1e-3, s)
        x0 = cases.initial_state(system, u, p, ex, s)[None, :]
        ys = responses(Batch.of(system, sampled, t, x0=x0, weights=weights, method="lapack"))
        series.update({f"{ex}_H{a:g}": y for a, y in zip(amps, ys, strict=True)})
        out[ex] = [metric(y, s) for y in ys]
    series["t"] = np.arange(next(iter(series.values())).size) / s.fs
    return {"amplitudes_mm": amps, "pp": out, "distribution": DISTRIBUTION, "v0": p.v0}


def _crossing(values: np.ndarray, xs: np.ndarray) -> float:
    try:
        return float(crossing_by_interpolation(values, xs, LIMIT))
    except ValueError:
        return float("nan")


def compute_fig10(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """Maximum peak-to-peak against amplitude for the four rail models.

    Keys: ``amplitudes_mm``, ``pp`` {model: [...]}, ``crossing_mm`` {model: amplitude at the
    limit, or null}, ``crossing_linear_mm`` {model: LIMIT / slope}, ``per_mm`` {model: metric
    per mm}, ``max_deviation_from_linear`` (relative), ``worst`` (model with the lowest
    crossing).
    """
    pp, cross, lin, per_mm, dev = {}, {}, {}, {}, 0.0
    for ex in EXCITATIONS:
        v = sweep_array(
            "amplitude",
            AMPLITUDES_MM,
            excitation=ex,
            distribution=DISTRIBUTION,
            params=p,
            settings=s,
        )
        pp[ex] = v
        slope = v[0] / AMPLITUDES_MM[0]
        per_mm[ex] = slope
        dev = max(dev, float(np.max(np.abs(v - slope * AMPLITUDES_MM)) / np.max(v)))
        cross[ex] = _crossing(v, AMPLITUDES_MM)
        lin[ex] = LIMIT / slope
    worst = min(lin, key=lin.get)
    return {
        "amplitudes_mm": AMPLITUDES_MM,
        "pp": pp,
        "crossing_mm": cross,
        "crossing_linear_mm": lin,
        "per_mm": per_mm,
        "max_deviation_from_linear": dev,
        "worst": worst,
        "distribution": DISTRIBUTION,
        "limit": LIMIT,
        "v0": p.v0,
    }


def compute_fig11(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """Stepped rail, H = [run] amplitude, velocity 3.25-5 m/s.

    Keys: ``velocity``, ``pp``, ``frequency_hz`` (v0 / spatial period of the stepped model used),
    ``frequency_text_hz`` (v0 / delta_l, the mapping Sec. 3.3's numbers fit), ``period_m``,
    ``trend``, ``crossing_velocity`` (first upward crossing of the limit, null if none; equal to
    the first velocity if already above), ``above_at_start``, ``harmonic_peaks``: each peak of
    prominence >= 5 % of the curve's maximum explained by the rail harmonic of largest steady
    response there (:func:`sim.rails.harmonics.explain_peaks`: ``velocity``, ``pp``, ``prominence``,
    ``n``, ``fundamental_hz``, ``harmonic_hz`` = n v0 / period, ``mode``, ``mode_hz``,
    ``mismatch`` = harmonic_hz / mode_hz - 1, ``share``, ``resonance_velocity``).
    """
    from elevib.sim.model.modal import modes
    from elevib.sim.rails.harmonics import explain_peaks

    v = sweep_array(
        "velocity",
        VELOCITIES,
        excitation="stepped",
        distribution=DISTRIBUTION,
        amplitude=p.amplitude,
        params=p,
        settings=s,
    )
    period = s.period or DEFAULT_PERIODS["stepped"] * p.delta_l
    return {
        "velocity": VELOCITIES,
        "pp": v,
        "frequency_hz": VELOCITIES / period,
        "frequency_text_hz": VELOCITIES / p.delta_l,
        "period_m": period,
        "crossing_velocity": _crossing(v, VELOCITIES),
        "above_at_start": bool(v[0] >= LIMIT),
        **describe_curve(VELOCITIES, v),
        "harmonic_peaks": explain_peaks(
            p,
            VELOCITIES,
            v,
            {m.name: m.f_natural for m in modes(p) if m.name.startswith("cabin")},
            period=s.period,
            distribution=DISTRIBUTION,
            h=s.height,
            lead=s.lead,
        ),
        "H_mm": p.amplitude * 1e3,
    }


def compute_fig12(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """Stepped rail, H = [run] amplitude, load 0-2000 kg.

    Keys: ``load_kg``, ``m0_kg``, ``pp``, ``trend``, ``argmax_load``, ``extrema``, ``H_mm``.
    """
    loads = LOADS[LOADS <= p.rated_load]
    v = sweep_array(
        "load",
        loads,
        excitation="stepped",
        distribution=DISTRIBUTION,
        amplitude=p.amplitude,
        params=p,
        settings=s,
    )
    m0 = np.array([p.with_load(x).m0 for x in loads])
    return {
        "load_kg": loads,
        "m0_kg": m0,
        "pp": v,
        "argmax_load": float(loads[np.argmax(v)]),
        **describe_curve(loads, v),
        "H_mm": p.amplitude * 1e3,
    }


def compute_fig13(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """Stepped rail, H = [run] amplitude, shoe spacing L = 3.2-5.0 m (centroid fixed).

    Keys: ``spacing_m``, ``pp``, ``phase_pi`` (2 L / period, the top-bottom phase difference in
    units of pi for the stepped period used), ``argmax_m``, ``argmin_m``, ``extrema``, ``trend``.
    """
    v = sweep_array(
        "spacing",
        SPACINGS,
        excitation="stepped",
        distribution=DISTRIBUTION,
        amplitude=p.amplitude,
        params=p,
        settings=s,
    )
    period = s.period or DEFAULT_PERIODS["stepped"] * p.delta_l
    return {
        "spacing_m": SPACINGS,
        "pp": v,
        "phase_pi": 2 * SPACINGS / period,
        "period_m": period,
        "argmax_m": float(SPACINGS[np.argmax(v)]),
        "argmin_m": float(SPACINGS[np.argmin(v)]),
        **describe_curve(SPACINGS, v),
        "H_mm": p.amplitude * 1e3,
    }


def compute_fig14(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """Each rail model, H = [run] amplitude, guide-shoe stiffness k2 = 60-150 N/mm.

    Keys: ``k2_N_per_mm``, ``pp`` {model: [...]}, ``trend`` {model: ...}, ``extrema`` {model}.
    """
    pp, tr, ex_, curve = {}, {}, {}, {}
    # Every model against the same cars in one call (systems, plans and weights made once).
    rows = sweep_arrays(
        "k2",
        K2_VALUES,
        EXCITATIONS,
        distribution=DISTRIBUTION,
        amplitude=p.amplitude,
        params=p,
        settings=s,
    )
    for ex, v in zip(EXCITATIONS, rows, strict=True):
        curve[ex] = describe_curve(K2_VALUES, v)
        pp[ex], tr[ex], ex_[ex] = v, curve[ex]["trend"], curve[ex]["extrema"]
    return {
        "k2_N_per_mm": K2_VALUES,
        "pp": pp,
        "trend": tr,
        "extrema": ex_,
        "curve": curve,
        "distribution": DISTRIBUTION,
        "H_mm": p.amplitude * 1e3,
        "v0": p.v0,
    }


def compute_modes(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """Keys: ``modes`` [{index, name, f_undamped, f_damped, zeta, shape (x, theta, x1..x4),
    node_height}], ``coordinates``, ``l1``, ``l2``."""
    from elevib.sim.model.modal import modes

    rows = [m.as_record() for m in modes(p)]
    # cabin modes have a node (a height that stays still); roller modes have none (NaN)
    cabin = [row for row in rows if np.isfinite(row["node_height"] or np.nan)]
    rollers = [row for row in rows if row not in cabin]
    est = estimates(p, cabin_zeta=cabin[0]["zeta"] if cabin else None, fs=s.fs)
    if cabin and rollers:
        est["rollers_over_cabin"] = min(r["f_undamped"] for r in rollers) / cabin[0]["f_undamped"]
    return {
        "modes": rows,
        "coordinates": ["x", "theta", "x1", "x2", "x3", "x4"],
        "l1": p.l1,
        "l2": p.l2,
        "estimates": est,
        "cabin": [row["index"] for row in cabin],
        "rollers": [row["index"] for row in rollers],
        "roller_range_hz": [
            min(r["f_undamped"] for r in rollers),
            max(r["f_undamped"] for r in rollers),
        ]
        if rollers
        else None,
    }


def compute_frf(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """Rail displacement -> cabin acceleration at ``settings.height`` for a harmonic rail.

    Keys: ``frequency_hz``, per distribution ``magnitude`` [(m/s^2)/m], ``phase_deg``
    (unwrapped, against the rail at the lagging shoes) and ``phase_centered_deg`` (wrapped to
    [-180, 180), against the rail at mid-span between top and bottom shoes: the pure delay
    ``centre_delay_s`` = t0 / 2 = L / (2 v0) removed), ``excitation_hz`` {model: v0 / printed
    period}, ``notch_spacing_hz`` (v0 / L), ``notch_predicted_hz`` ((k + 1/2) v0 / L below 20 Hz:
    where a rail wave reaches top and bottom shoes in antiphase, the unilateral notches),
    ``notch_found_hz`` (local minima of the unilateral magnitude below 20 Hz).
    """
    from elevib.sim.model.modal import frequency_response

    # Dense enough for the notches of the shoe delay (every v0 / L = 0.71 Hz at Table 1).
    f = np.round(np.geomspace(0.05, 200.0, 3000), 10)
    out = {}
    for d in ("parallel", "unilateral"):
        H = frequency_response(p, f, d, output="a_h", h=s.height, lead=s.lead)
        centred = np.degrees(np.angle(H * np.exp(-1j * np.pi * f * p.t0)))
        out[d] = {
            "magnitude": np.abs(H),
            "phase_deg": np.degrees(np.unwrap(np.angle(H))),
            "phase_centered_deg": (centred + 180.0) % 360.0 - 180.0,
        }
    exc = {ex: p.v0 / (DEFAULT_PERIODS[ex] * p.delta_l) for ex in EXCITATIONS}
    mag = out["unilateral"]["magnitude"]
    peak = int(np.argmax(mag))
    i = np.arange(1, f.size - 1)
    found = f[i[(mag[i] < mag[i - 1]) & (mag[i] <= mag[i + 1]) & (f[i] < 20.0)]]
    k = np.arange(int(20.0 * p.t0 + 0.5))
    return {
        "frequency_hz": f,
        "response": out,
        "excitation_hz": exc,
        "peak_hz": float(f[peak]),
        "peak_value": float(mag[peak]),
        "v0": p.v0,
        "t0_s": p.t0,
        "centre_delay_s": p.t0 / 2,
        "notch_spacing_hz": 1 / p.t0,
        "notch_predicted_hz": (k + 0.5) / p.t0,
        "notch_found_hz": found,
    }


def compute_hypotheses(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """Fig. 10's limit amplitudes under each reading (:mod:`reports.data.compute_hypotheses`)."""
    from elevib.reports.data.compute_hypotheses import compute_hypotheses as run

    return run(p, s)


def compute_printed(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """The printed-equation variants (:mod:`reports.data.printed_model`)."""
    from elevib.reports.data.printed_model import compute_printed as run

    return run(p, s)


def compute_instrument(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """The instrument reading (:mod:`reports.data.instrument_results`)."""
    from elevib.reports.data.instrument_results import compute_instrument as run

    return run(p, s)


def compute_validity(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """Where the linear model loses contact (``compute_contact.compute_validity``)."""
    from elevib.reports.data.compute_contact import compute_validity as run

    return run(p, s)


def compute_nonlinear(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """The Hertz model with lift-off (:func:`reports.data.compute_contact.compute_nonlinear`)."""
    from elevib.reports.data.compute_contact import compute_nonlinear as run

    return run(p, s, {} if series is None else series)


def compute_rails(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """The user's rails of the ``[rails]`` table (:mod:`reports.data.compute_rails`)."""
    from elevib.reports.data.compute_rails import compute_rails as run

    return run(p, s, params_file, {} if series is None else series)


def compute_tyre(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """The tyre-stiffness hypothesis (:mod:`reports.data.compute_tyre`)."""
    from elevib.reports.data.compute_tyre import compute_tyre as run

    return run(p, s)


def compute_sensitivity(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """The sensitivity of the limit amplitudes (:mod:`reports.data.compute_sensitivity`)."""
    from elevib.reports.data.compute_sensitivity import compute_sensitivity as run

    return run(p, s)


def compute_instrument_sweeps(
    p: Parameters, s: Settings, series: dict | None = None, params_file: str | None = None
) -> dict:
    """Figs. 11-14 as the instrument reads them
    (:mod:`reports.data.compute_instrument_sweeps`)."""
    from elevib.reports.data.compute_instrument_sweeps import compute_instrument_sweeps as run

    return run(p, s)


#: The one signature of a target: the parameters, the settings, a dict the target may fill with
#: the columns of its series CSV (``t`` and one per curve; nothing: no CSV; ``None``: the
#: target's own, not kept), and the parameter file the parameters came from (read by the
#: targets that need more of it, e.g. the ``[rails]`` table); returns the data of its JSON file.
Target = Callable[[Parameters, Settings, dict, str | None], dict]

#: The one table of the targets: every data file ``data/NAME.json`` is ``TARGETS[NAME]``.
TARGETS: dict[str, Target] = {
    "table1": compute_table1,
    "contact": compute_contact,
    "fig8": compute_fig8,
    "fig9": compute_fig9,
    "fig10": compute_fig10,
    "fig11": compute_fig11,
    "fig12": compute_fig12,
    "fig13": compute_fig13,
    "fig14": compute_fig14,
    "modes": compute_modes,
    "frf": compute_frf,
    "hypotheses": compute_hypotheses,
    "printed": compute_printed,
    "instrument": compute_instrument,
    "validity": compute_validity,
    "nonlinear": compute_nonlinear,
    "rails": compute_rails,
    "tyre": compute_tyre,
    "sensitivity": compute_sensitivity,
    "instrument_sweeps": compute_instrument_sweeps,
}


def check_report_parameters(params: Parameters, params_file: str | Path | None = None) -> None:
    """Refuse parameters a report cannot be meaningful for (before anything is computed).

    Figs. 8 and 11-14 run at the file's ``[run] amplitude``; at ``H = 0`` every response is zero
    and their ratios and trends are undefined.  The contact section's Hertz cases must fit
    :data:`sim.limits.REPORT_HERTZ_MAX_STEPS` each (:func:`sim.contact.hertz.work_estimate`).
    A file's ``[run] rise = "envelope"`` is refused: the report reproduces the paper's printed
    steps and computes the envelope as one hypothesis of its own (its finite-rise row).
    """
    rise = load_run_settings(params_file).get("rise", "step")
    if rise != "step":
        raise ValueError(
            f"{params_file}: run.rise = {rise!r}: a report reproduces the paper's printed steps "
            "(rise = step; its finite-rise row computes the envelope); elevib simulate, sweep "
            "and study map take this key"
        )
    if not params.amplitude > 0:
        raise ValueError(
            f"run.amplitude = {params.amplitude * 1e3:g} mm: a report needs H > 0 (Figs. 8 and "
            "11-14 are computed at this amplitude); elevib simulate accepts 0"
        )
    # The contact section integrates tens of Hertz cases: refuse stiff shoes up front.
    from elevib.sim.contact.hertz import work_estimate
    from elevib.sim.limits import REPORT_HERTZ_MAX_STEPS, LimitError

    try:
        work_estimate(params, Settings(), REPORT_HERTZ_MAX_STEPS)
    except LimitError as exc:
        raise LimitError(
            f"{str(exc).split(' (use ')[0]} for each of the report's contact cases; "
            "elevib simulate, sweep and study run these shoes with the linear contact"
        ) from None


def run_target(
    name: str,
    params: Parameters,
    settings: Settings,
    out_dir: Path,
    params_file: str | Path | None = None,
) -> Path:
    """Compute one target and write its data file(s); returns the JSON path.

    ``params_file`` is the parameter file ``params`` came from (see :data:`Target`); a target
    that fills its series writes ``data/NAME_series.csv`` too.
    """
    check_report_parameters(params, params_file)
    if name not in TARGETS:
        raise ValueError(f"target {name!r}: must be one of {', '.join(TARGETS)}")
    data_dir = Path(out_dir) / "data"
    series: dict = {}
    result = TARGETS[name](params, settings, series, params_file)
    if series:
        write_csv(data_dir / f"{name}_series.csv", {"t": series.pop("t"), **series})
    result["settings"] = {k: getattr(settings, k) for k in Settings.field_names()}
    return write_json(data_dir / f"{name}.json", result)


#: The targets that take longest, handed out first when they run on several processes.
LONG_FIRST = (
    "nonlinear",
    "tyre",
    "sensitivity",
    "instrument_sweeps",
    "fig14",
    "hypotheses",
    "validity",
    "printed",
    "fig13",
    "fig11",
    "fig9",
)


#: What a target imports lazily (beyond this module's imports): imported once by :func:`main`
#: before it forks, so that the children inherit the modules instead of each importing them
#: again (``scipy.signal`` alone costs about 1 s).
LAZY_IMPORTS = {
    "fig11": ("elevib.sim.rails.harmonics", "elevib.sim.model.modal"),
    "modes": ("elevib.sim.model.modal",),
    "frf": ("elevib.sim.model.modal",),
    "hypotheses": ("elevib.reports.data.compute_hypotheses", "scipy.signal"),
    "printed": ("elevib.reports.data.printed_model",),
    "instrument": ("elevib.reports.data.instrument_results", "scipy.signal"),
    "validity": ("elevib.reports.data.compute_contact",),
    "nonlinear": ("elevib.reports.data.compute_contact", "scipy.integrate", "scipy.signal"),
    "rails": ("elevib.reports.data.compute_rails",),
    "tyre": ("elevib.reports.data.compute_tyre", "scipy.signal"),
    "sensitivity": ("elevib.reports.data.compute_sensitivity", "scipy.signal"),
    "instrument_sweeps": ("elevib.reports.data.compute_instrument_sweeps", "scipy.signal"),
}


def _preload(names: list[str]) -> None:
    """Import what the targets ``names`` import lazily (:data:`LAZY_IMPORTS`)."""
    import importlib

    for module in dict.fromkeys(m for n in names for m in LAZY_IMPORTS.get(n, ())):
        importlib.import_module(module)


def _run_one(job: tuple[str, Parameters, Path, str | None]) -> Path:
    """:func:`run_target` for one ``(name, parameters, out_dir, params_file)`` (a worker of
    :func:`main`)."""
    name, params, out_dir, params_file = job
    return run_target(name, params, Settings(), out_dir, params_file)


def main(argv: list[str] | None = None) -> int:
    """Command line: ``python -m elevib.reports.data.compute NAME [NAME ...] --params F --out DIR``.

    One process starts (and imports) once; each named target then runs in a process forked
    from it (:func:`reports.parallel.run_all` with ``fresh``: no target sees another's leftovers,
    so every file's bytes are those of the target run alone), on up to ``--jobs N`` at a time
    (default: the ``-j`` of the make that runs it, :func:`reports.parallel.make_jobs`).
    """
    from elevib.reports.parallel import make_jobs, run_all
    from elevib.sim import allocator as _alloc

    _alloc.tune()
    ap = argparse.ArgumentParser(prog="python -m elevib.reports.data.compute", description=__doc__)
    ap.add_argument("names", nargs="+", choices=sorted(TARGETS), metavar="NAME")
    ap.add_argument("--params", default=None, help="parameter file (default: Table 1)")
    ap.add_argument("--out", default="build/report", help="output folder")
    ap.add_argument(
        "--jobs", type=int, default=None, help="worker processes (default: make's -j, else 1)"
    )
    args = ap.parse_args(argv)
    names = list(dict.fromkeys(args.names))
    names.sort(key=lambda n: LONG_FIRST.index(n) if n in LONG_FIRST else len(LONG_FIRST))
    jobs = make_jobs() if args.jobs is None else max(1, args.jobs)
    _preload(names)
    try:
        params = load_parameters(args.params)
        check_report_parameters(params, args.params)
        jobs_ = [(n, params, Path(args.out), args.params) for n in names]
        run_all(_run_one, jobs_, jobs, fresh=True)
    except ValueError as e:  # ParameterError included
        print(f"elevib report: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    from elevib.reports.process import run_step

    run_step(main)

__all__ = ["TARGETS", "Target", "run_target"]
