"""Data of the contact section: where the linear model holds, and the Hertz model past it.

Two targets of :mod:`reports.data.compute`:

``validity`` (:func:`compute_validity`)
    The amplitude at which the linear model first unloads a tyre completely
    (:mod:`sim.contact.validity`), for every rail model and distribution, from rest and steady.
``nonlinear`` (:func:`compute_nonlinear`)
    The Hertz model with lift-off (:mod:`sim.contact.hertz`) over the amplitudes of Figs. 9-10, its
    limit amplitudes, the small-amplitude check against the linear model with the tangent
    stiffness, the linear limit amplitudes for the three contact stiffnesses, and one stepped
    case past lift-off (series).

The limit amplitudes
--------------------
The nonlinear limit amplitude of a rail model (the ``H`` where the metric reaches ``LIMIT``)
comes from the curve's own records, with no simulation of its own where it can
(:func:`_limits`): below lift-off the record ``a_h(t; H)`` is a smooth function of the amplitude
(and exactly 0 at ``H = 0``), so the records of the :data:`STENCIL` amplitudes without lift-off
nearest the bracket are interpolated in ``H`` sample by sample and the metric of the
interpolated record is solved for ``LIMIT`` (Brent's method).  Only where the bracket's upper
end lifts off (on Table 1: the sinusoid, bracket 1.0-1.5 mm) is one more case simulated, at the
root extrapolated from the smooth records, and the root taken again with its record.  Error
against roots of direct simulations (Brent's method, rtol 1e-9, one case at a time), measured
on Table 1: at most 4e-6 relative over 20 s (pulsed 2.2e-6, stepped 3.9e-6, triangular 1.2e-7,
sinusoidal 6e-8) and 3e-6 over 1 s (tests/test_contact_limits.py asks 1e-5); the one secant
round used before this took as many simulations as rail models and was within 6e-5.
"""

from __future__ import annotations

import warnings

import numpy as np

from elevib.reports.data.sweep_ranges import DISTRIBUTION
from elevib.sim.cases.plan import Rail, case_batch_responses, plan_cases
from elevib.sim.cases.run import (
    EXCITATIONS,
    ResolutionWarning,
    Settings,
    case_system,
    metric,
)
from elevib.sim.cases.run import response as _response
from elevib.sim.contact import hertz as hz
from elevib.sim.contact import nonlinear
from elevib.sim.contact.validity import STATES, contact_losses
from elevib.sim.engines.solver import time_grid
from elevib.sim.model import kernels as _kernels
from elevib.sim.model.params import Parameters
from elevib.sim.names import DISTRIBUTIONS as _NAMES
from elevib.sim.readings.metrics import LIMIT

#: The left/right distributions of the loss-of-contact table, the report's own first.
DISTRIBUTIONS = (DISTRIBUTION, *(d for d in _NAMES if d != DISTRIBUTION))
#: Amplitudes of the nonlinear curves [mm] (Fig. 10's range, and Fig. 9's six amplitudes).
NL_AMPLITUDES_MM = (0.25, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5)
FIG9_AMPLITUDES_MM = (1.0, 1.5, 2.0, 2.5, 3.0, 3.5)
FIG9_MODELS = ("stepped", "pulsed")
#: The stepped case drawn past lift-off [mm] and the window drawn around its first lift-off [s].
LIFTOFF_CASE_MM = 2.0
LIFTOFF_WINDOW_S = (-0.01, 0.06)
#: Sampling rate of the drawn window [Hz] (a lift-off lasts a few milliseconds).
LIFTOFF_FS = 10_000.0
#: Amplitude of the small-amplitude check [mm].
SMALL_MM = 0.01
#: Records of the curves that a limit amplitude is interpolated from (:func:`_limits`).
STENCIL = 6


def compute_validity(p: Parameters, s: Settings) -> dict:
    """Keys: ``preload_N``, ``signs`` (s_i of rollers 1-4), ``k1_N_per_mm``,
    ``contact_loss_amplitude_mm`` {state: {distribution: {model: mm or null}}},
    ``unloading_N_per_mm``, ``roller``, ``time_s`` (same nesting), ``fig_range_mm`` [1.0, 3.5].
    """
    amp: dict = {}
    per: dict = {}
    roller: dict = {}
    when: dict = {}
    p0 = None
    losses = contact_losses(p, EXCITATIONS, DISTRIBUTIONS, tuple(STATES), s)
    for state in STATES:
        for d in (amp, per, roller, when):
            d[state] = {}
        for dist in DISTRIBUTIONS:
            for d in (amp, per, roller, when):
                d[state][dist] = {}
            for ex in EXCITATIONS:
                c = losses[state, dist, ex]
                p0 = c.preload
                finite = np.isfinite(c.amplitude)
                amp[state][dist][ex] = c.amplitude * 1e3 if finite else None
                per[state][dist][ex] = c.per_H * 1e-3
                roller[state][dist][ex] = c.roller
                when[state][dist][ex] = c.time
    return {
        "preload_N": p0,
        "signs": list(_kernels.CONTACT_SIGNS),
        "k1_N_per_mm": p.k1 * 1e-3,
        "contact_loss_amplitude_mm": amp,
        "unloading_N_per_mm": per,
        "roller": roller,
        "time_s": when,
        "fig_range_mm": [1.0, 3.5],
        "distribution": DISTRIBUTION,
    }


def response(*args, **kw):
    """:func:`sim.cases.run.response` without the resolution warning (the tangent stiffness puts the
    roller modes at 105 Hz, just above the 100 Hz that 10 samples per period at 1 kHz resolve;
    the metric is taken on the cabin, where they hardly show)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ResolutionWarning)
        return _response(*args, **kw)


def _summary(r: hz.HertzResponse, s: Settings, keep: bool) -> dict:
    """Metric, contact summary and (``keep``) the cabin acceleration of one nonlinear response
    (the only series the target writes; a task sends what it keeps back through a pipe)."""
    out = {
        "pp": metric(r.a_h, s),
        "min_N": float(r.N.min()),
        "liftoffs": r.liftoff_count(),
        "off_time_s": [float(sum(b - a for a, b in iv)) for iv in r.liftoff],
        "shallowest_liftoff_m": min((d for ds in r.depth for d in ds), default=None),
        "deepest_graze_m": max((d for ds in r.graze_depth for d in ds), default=None),
    }
    if keep:
        out["first_liftoff_s"] = next((e[0] for e in r.events if e[2] == "lift-off"), None)
        out["a_h"] = r.a_h
    return out


def _extreme(by: dict, key: str, pick) -> float | None:
    """``pick`` (min or max) of ``key`` [m] over the cases ``by`` that have it, in mm."""
    vals = [v[key] for v in by.values() if v[key] is not None]
    return pick(vals) * 1e3 if vals else None


def _simulate(p: Parameters, s: Settings, cases, keep=(), records=None) -> list[dict]:
    """Nonlinear responses of ``cases`` [(rail model, H [mm])], all in one stacked integration
    (:func:`sim.contact.nonlinear.simulate_rails`); ``keep``: the cases whose series are
    returned;
    ``records``: a dict that receives the cabin acceleration of every case, ``{case: a_h}``."""
    sysm = hz.HertzSystem.from_parameters(p, height=s.height)
    rails = [hz.Rail.build(p, ex, DISTRIBUTION, a * 1e-3, s.duration) for ex, a in cases]
    t = time_grid(s.duration, s.fs)
    # (tyre damping, c1 > 0: the force jumps at a touch-down; rail by rail, the reference engine)
    rs = nonlinear.simulate_rails(sysm, rails, t)
    if records is not None:
        records.update((c, r.a_h) for c, r in zip(cases, rs, strict=True))
    return [_summary(r, s, c in keep) for c, r in zip(cases, rs, strict=True)]


#: The rail models integrated together, one stacked integration each (:func:`_rails_curves`):
#: two stacks of two rails take 0.6x the CPU time of one stack per rail (LSODA's steps and
#: restarts are shared; the sinusoid, which has no knots, with the triangle, which has few),
#: and two stacks keep two processes busy under ``make -j2``.  A model not listed gets a stack
#: of its own.
NL_STACKS = (("pulsed", "stepped"), ("sinusoidal", "triangular"))


def _stacks() -> list[tuple[str, ...]]:
    """:data:`NL_STACKS` of the known rail models, then any other model alone."""
    stacks = [st for st in (tuple(ex for ex in st if ex in EXCITATIONS) for st in NL_STACKS) if st]
    listed = {ex for st in stacks for ex in st}
    return stacks + [(ex,) for ex in EXCITATIONS if ex not in listed]


def _rails_curves(args, records=None) -> dict:
    """A task: the curves of some rail models, :data:`NL_AMPLITUDES_MM` and :data:`SMALL_MM` of
    each, in one stacked integration: ``{model: {H_mm: summary}}`` (``records``: see
    :func:`_simulate`)."""
    p, s, models, keep = args
    amps = [*NL_AMPLITUDES_MM, SMALL_MM]
    cases = [(ex, a) for ex in models for a in amps]
    keep = [(ex, a) for ex in models for a in keep.get(ex, ())]
    res = _simulate(p, s, cases, keep=keep, records=records)
    n = len(amps)
    return {
        ex: dict(zip(amps, res[i * n : (i + 1) * n], strict=True)) for i, ex in enumerate(models)
    }


def _stack_task(args) -> dict:
    """A task: :func:`_rails_curves` of some rail models and their limit amplitudes
    (:func:`_limits`, from the records of the same task): ``{model: {"by", "limit_mm"}}``."""
    p, s, models, _ = args
    records: dict = {}
    by = _rails_curves(args, records)
    lim = _limits(p, s, by, records)
    return {ex: {"by": by[ex], "limit_mm": lim[ex]} for ex in models}


def _window(t1: float | None, duration: float) -> list[float]:
    """The time window drawn around the first lift-off (the whole record if there is none)."""
    if t1 is None:
        return [0.0, duration]
    return [max(0.0, t1 + LIFTOFF_WINDOW_S[0]), min(duration, t1 + LIFTOFF_WINDOW_S[1])]


def _liftoff_series(
    p: Parameters, s: Settings, sysm: hz.HertzSystem, ex: str, h_mm: float, window: list[float]
) -> dict:
    """Tyre forces (Hertz and linear, ``P0 + s_i F_i``) and gaps [mm] in ``window``, at
    :data:`LIFTOFF_FS`."""
    sw = s.replace(fs=LIFTOFF_FS, duration=window[1])
    r = nonlinear.case_response(p, ex, DISTRIBUTION, h_mm * 1e-3, sw)
    lin = response(p, ex, DISTRIBUTION, h_mm * 1e-3, sw, outputs=("F1", "F2", "F3", "F4"))
    sel = r.t >= window[0] - 1e-12
    out = {"t": r.t[sel]}
    for i in range(4):
        out[f"N{i + 1}"] = r.N[i][sel]
        out[f"gap{i + 1}"] = np.maximum(-r.delta[i][sel], 0.0) * 1e3
        out[f"N{i + 1}_linear"] = sysm.P0 + _kernels.CONTACT_SIGNS[i] * lin[f"F{i + 1}"][sel]
    return out


def _call(task):
    """``func(*args)`` of a ``(func, args)`` task (a process-pool task)."""
    func, args = task
    return func(*args)


def _map(tasks: list, jobs: int | None = None) -> list:
    """The values of the ``(func, args)`` tasks (in order of submission), on up to ``jobs``
    processes at a time (default: the ``-j`` of the make that runs this,
    :func:`reports.parallel.make_jobs`; so one at a time at ``-j1`` or outside make).

    Each task runs in a process forked from this one (``fresh``), so its numbers do not depend
    on the number of processes nor on which task ran before it (see
    :func:`reports.parallel.run_all`)."""
    from elevib.reports.parallel import make_jobs, run_all

    return run_all(_call, tasks, make_jobs() if jobs is None else jobs, fresh=True)


def curves(p: Parameters, s: Settings, keep: dict | None = None, extra=()) -> dict[str, dict]:
    """The nonlinear curves of all rail models and their limit amplitudes (:func:`_stack_task`,
    one task per stack of :data:`NL_STACKS`, on make's ``-j`` processes):
    {model: {"by": {H_mm: summary}, "limit_mm": float}}; ``keep`` {model: amplitudes whose
    series are kept}.
    ``extra``: more ``(func, args)`` tasks for the pool, run after the curves; their values are
    under the key ``"extra"``."""
    keep = keep or {}
    stacks = _stacks()
    tasks = [(_stack_task, ((p, s, st, keep),)) for st in stacks]
    values = _map([*tasks, *extra])
    out: dict = {ex: v for value in values[: len(stacks)] for ex, v in value.items()}
    out["extra"] = values[len(stacks) :]
    return out


def _lagrange(nodes: list[float], records: list[np.ndarray], h: float) -> np.ndarray:
    """The record at amplitude ``h`` of the Lagrange polynomial through ``records`` at
    ``nodes`` (sample by sample)."""
    out = np.zeros_like(records[0])
    for i, (hi, r) in enumerate(zip(nodes, records, strict=True)):
        w = 1.0
        for j, hj in enumerate(nodes):
            if j != i:
                w *= (h - hj) / (hi - hj)
        out += w * r
    return out


def _interpolated_root(s: Settings, smooth: dict[float, np.ndarray], lo: float, hi: float):
    """The amplitude in ``[lo, hi]`` where the metric of the interpolated record is LIMIT, or
    None: the records ``smooth`` {H_mm: a_h} (no lift-off) nearest the bracket, :data:`STENCIL`
    of them, interpolated in the amplitude sample by sample (:func:`_lagrange`)."""
    from scipy.optimize import brentq

    mid = 0.5 * (lo + hi)
    nodes = sorted(sorted(smooth, key=lambda h: (abs(h - mid), h))[:STENCIL])
    recs = [smooth[h] for h in nodes]

    def g(h: float) -> float:
        return metric(_lagrange(nodes, recs, h), s) - LIMIT

    g_lo, g_hi = g(lo), g(hi)
    if len(nodes) < 2 or not g_lo < 0.0 < g_hi:
        return None
    return float(brentq(g, lo, hi, xtol=1e-12, rtol=1e-12))


def _limits(p: Parameters, s: Settings, by: dict, records: dict) -> dict[str, float]:
    """Nonlinear amplitudes at the limit {model: mm} from the curves ``by`` {model: {H_mm:
    summary}} and their ``records`` {(model, H_mm): a_h}.

    Below lift-off the record ``a_h(t; H)`` is a smooth function of the amplitude (and exactly 0
    at ``H = 0``, from rest), so the limit is the root of the metric of the record interpolated
    in ``H`` (:func:`_interpolated_root`) through the :data:`STENCIL` records without lift-off
    nearest the bracket (the two amplitudes whose metrics enclose LIMIT).  Where the bracket's
    upper end lifts off, the root is extrapolated past the last smooth record; one more case is
    then simulated there (the models of this call in one integration) and the root taken again
    with its record, inside the narrower bracket.  Error: see the module doc."""
    out: dict[str, float] = {}
    todo: dict[str, tuple] = {}
    for ex, c in by.items():
        amps = sorted(c)
        pp = np.array([c[a]["pp"] for a in amps])
        above = np.flatnonzero(pp >= LIMIT)
        if above.size == 0:
            out[ex] = float("nan")
            continue
        k = int(above[0])
        lo, hi = (0.0, amps[0]) if k == 0 else (amps[k - 1], amps[k])
        smooth = {a: records[ex, a] for a in amps if not sum(c[a]["liftoffs"])}
        smooth[0.0] = np.zeros_like(records[ex, amps[0]])  # exact: no rail, no motion
        f_lo = pp[k - 1] - LIMIT if k else -LIMIT
        secant = lo - f_lo * (hi - lo) / (pp[k] - LIMIT - f_lo)
        root = _interpolated_root(s, smooth, lo, hi) if hi in smooth else None
        if root is None:
            est = _interpolated_root(s, smooth, lo, hi + (hi - lo))  # past the last record
            est = secant if est is None or est > hi else est
            todo[ex] = ([lo, hi, f_lo, pp[k] - LIMIT], smooth, est)
        else:
            out[ex] = root
    if todo:
        cases = [(ex, v[2]) for ex, v in todo.items()]
        rec: dict = {}
        res = _simulate(p, s, cases, records=rec)
        for (ex, a), r in zip(cases, res, strict=True):
            br, smooth, _ = todo[ex]
            if not sum(r["liftoffs"]):
                smooth[a] = rec[ex, a]
            fm = r["pp"] - LIMIT
            br[:] = [a, br[1], fm, br[3]] if fm < 0 else [br[0], a, br[2], fm]
            root = _interpolated_root(s, smooth, br[0], br[1])
            lo, hi, f_lo, f_hi = br  # no root of the interpolant: the secant
            out[ex] = lo - f_lo * (hi - lo) / (f_hi - f_lo) if root is None else root
    return out


def linear_limits(p: Parameters, s: Settings, k1: float) -> dict[str, float]:
    """Linear limit amplitudes [mm] (LIMIT over the metric per mm) with tyre stiffness ``k1``."""
    q = p.replace(k1=k1)
    return {
        ex: LIMIT / metric(response(q, ex, DISTRIBUTION, 1e-3, s)["a_h"], s) for ex in EXCITATIONS
    }


def _linear_metrics(p: Parameters, s: Settings, runs: list[tuple[float, float]]) -> list[dict]:
    """The metric of the linear model for each ``(k1 [N/m], H [m])`` of ``runs`` and every rail
    model, ``[{model: metric}]``: what :func:`linear_limits` reads of one response per case,
    by the case planner (:func:`sim.cases.plan.case_batch_responses`): the rails of each
    (model, H) built once (``k1`` changes no rail) and the cases of one ``k1`` simulated
    together (the solver's discretisation)."""
    k1s = list(dict.fromkeys(k for k, _ in runs))
    # the roller modes near 100 Hz: see response
    systems = [case_system(p.replace(k1=k1), s) for k1 in k1s]
    cases = [(i, ex) for i in range(len(runs)) for ex in EXCITATIONS]
    rails = [Rail(p, ex, runs[i][1]) for i, ex in cases]
    sys_of = [k1s.index(runs[i][0]) for i, _ in cases]
    plan = plan_cases(systems, rails, sys_of, range(len(cases)), DISTRIBUTION, s)
    out: list[dict] = [{} for _ in runs]
    for (i, ex), row in zip(cases, case_batch_responses(plan), strict=True):
        out[i][ex] = metric(row, s)
    return out


def _linear_part(p: Parameters, s: Settings, stiff: dict, lin_t: Parameters) -> tuple:
    """``({stiffness: linear_limits}, {model: metric at SMALL_MM with lin_t})``, all the linear
    responses in one :func:`_linear_metrics`."""
    runs = [(k1, 1e-3) for k1 in stiff.values()] + [(lin_t.k1, SMALL_MM * 1e-3)]
    *per_mm, ref = _linear_metrics(p, s, runs)  # lin_t is p with the tangent k1
    lim = {k: {ex: LIMIT / m[ex] for ex in EXCITATIONS} for k, m in zip(stiff, per_mm, strict=True)}
    return lim, ref


def compute_nonlinear(p: Parameters, s: Settings, series: dict) -> dict:
    """Keys: ``amplitudes_mm``, ``pp`` {model: [...]}, ``min_contact_N``, ``liftoffs`` (total
    over the rollers), ``off_time_s`` {model: [...]}, ``limit_mm`` {model} (nonlinear),
    ``linear_limit_mm`` {"table1", "secant", "tangent": {model}}, ``stiffness_N_per_mm``
    {same keys}, ``small`` {H_mm, pp_rel_diff {model}} (Hertz against the linear model with the
    tangent stiffness), ``preload_N``, ``delta0_mm``, ``liftoff_case`` {model, H_mm, window_s,
    liftoffs, min_N}.  Series: ``t``, ``<model>_H<h>`` (Fig. 9's stepped and pulsed panels,
    Hertz).  ``liftoff_case.series`` {t, N1..N4, gap1..gap4 [mm], N1_linear..N4_linear} is the
    window drawn.
    """
    sysm = hz.HertzSystem.from_parameters(p, height=s.height)
    amps = np.asarray(NL_AMPLITUDES_MM)
    liftoff_case = ("stepped", LIFTOFF_CASE_MM)
    keep = {ex: [float(a) for a in amps if a in FIG9_AMPLITUDES_MM] for ex in FIG9_MODELS}
    keep.setdefault(liftoff_case[0], []).append(float(liftoff_case[1]))
    kt = sysm.tangent_stiffness
    stiff = {"table1": p.k1, "secant": sysm.P0 / sysm.delta0, "tangent": kt}
    lin_t = p.replace(k1=kt)
    # The linear responses (limits for the three stiffnesses, the small-amplitude references)
    # as one more pool task, while the other process finishes its curves.
    cur = curves(p, s, keep, extra=[(_linear_part, (p, s, stiff, lin_t))])
    lin_lim, small_ref = cur.pop("extra")[0]
    by = {(ex, float(a)): r for ex, c in cur.items() for a, r in c["by"].items()}
    pp = {ex: [by[(ex, float(a))]["pp"] for a in amps] for ex in EXCITATIONS}
    t = time_grid(s.duration, s.fs)
    series["t"] = t
    for ex in FIG9_MODELS:
        for a in FIG9_AMPLITUDES_MM:
            series[f"{ex}_H{a:g}"] = by[(ex, float(a))]["a_h"]
    case = by[(liftoff_case[0], float(liftoff_case[1]))]
    window = _window(case["first_liftoff_s"], s.duration)
    lift_series = _liftoff_series(p, s, sysm, *liftoff_case, window)
    small = {ex: by[(ex, SMALL_MM)]["pp"] / small_ref[ex] - 1.0 for ex in EXCITATIONS}
    return {
        "amplitudes_mm": amps,
        "pp": pp,
        "min_contact_N": {ex: [by[(ex, float(a))]["min_N"] for a in amps] for ex in EXCITATIONS},
        "liftoffs": {ex: [sum(by[(ex, float(a))]["liftoffs"]) for a in amps] for ex in EXCITATIONS},
        "off_time_s": {
            ex: [max(by[(ex, float(a))]["off_time_s"]) for a in amps] for ex in EXCITATIONS
        },
        "limit_mm": {ex: cur[ex]["limit_mm"] for ex in EXCITATIONS},
        "linear_limit_mm": lin_lim,
        "stiffness_N_per_mm": {k: v * 1e-3 for k, v in stiff.items()},
        "small": {"H_mm": SMALL_MM, "pp_rel_diff": small},
        "preload_N": sysm.P0,
        "delta0_mm": sysm.delta0 * 1e3,
        "liftoff_gap_mm": hz.LIFTOFF_GAP * 1e3,
        "shallowest_liftoff_mm": _extreme(by, "shallowest_liftoff_m", min),
        "deepest_graze_mm": _extreme(by, "deepest_graze_m", max),
        "distribution": DISTRIBUTION,
        "liftoff_case": {
            "model": liftoff_case[0],
            "H_mm": liftoff_case[1],
            "window_s": window,
            "fs_Hz": LIFTOFF_FS,
            "liftoffs": case["liftoffs"],
            "off_time_s": case["off_time_s"],
            "min_N": case["min_N"],
            "first_liftoff_s": case["first_liftoff_s"],
            "min_linear_N": float(min(np.min(lift_series[f"N{i + 1}_linear"]) for i in range(4))),
            "series": lift_series,
        },
    }
