"""Fig. 10's four limit amplitudes of many cars at once, in the two readings of the report.

* **literal** (as Fig. 10): max - min of the unweighted centroid acceleration, from rest, over
  the record of :class:`sim.cases.run.Settings` (or at another ``height``);
* **instrument** (as :mod:`reports.data.instrument_results`): at the floor point ``h = -l2``, in the
  periodic steady state, Wd-weighted after :data:`WARMUP_S` s of steady running, the lower of the
  amplitudes at which the ISO 18738-1 maximum peak-to-peak reaches 0.20 m/s² and its A95 reaches
  0.15 m/s² (GB/T 10058).

The model is linear in the rail amplitude ``H``: each car and rail model is simulated once at
``H = 1 mm`` and the limit amplitude is the limit over the metric per mm (``tests/test_solver.py``
checks the linearity).  The cases of a call, every car on every rail model, are planned by the
case planner (:func:`sim.cases.plan.plan_cases`: the rails that are the same numbers, cars that
differ only where the rails do not read them, built once) and run by
:func:`sim.cases.plan.case_batch_metrics` in one call of the engine interface
(:func:`sim.engines.dispatch.responses`, which takes the block engine for the reduction) while
their distinct rails fit its budget: the systems' matrices in one vectorised call, the
recurrences as matrix products over all the cases.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from elevib.reports.data.sweep_ranges import DISTRIBUTION, H_REF, WARMUP_S
from elevib.sim.cases.plan import Rail, case_batch_metrics, plan_cases
from elevib.sim.cases.run import case_systems
from elevib.sim.cases.settings import Settings
from elevib.sim.model.params import Parameters
from elevib.sim.rails.excitation import EXCITATIONS
from elevib.sim.readings import metrics as mt
from elevib.sim.readings import weighting as wt
from elevib.sim.readings.metrics import GBT10058_LIMITS, LIMIT

#: A function ``(p, excitation) -> Rail``: the planner's rail of car ``p`` on a rail model
#: (:class:`sim.cases.plan.Rail`, at the amplitude the metric is divided by).
RailsOf = Callable[[Parameters, str], Rail]


def _systems(ps: Sequence[Parameters], heights: Sequence[float], sh: Settings) -> list:
    """One system per car, each with its output at its own height (grouped by height)."""
    out: list = [None] * len(ps)
    for h in dict.fromkeys(heights):
        idx = [i for i, x in enumerate(heights) if x == h]
        for i, sy in zip(
            idx, case_systems([ps[i] for i in idx], sh.replace(height=h)), strict=True
        ):
            out[i] = sy
    return out


def _plan(ps, systems, excitations, rails: RailsOf | None, amplitude: float, sh: Settings):
    """Every car on every rail model, rail-major (case ``k * len(ps) + j``: car ``j`` on model
    ``k``), a rail a case: the planner finds the rails that are the same numbers (the cars that
    differ only where the rails do not read them) and builds each once."""
    rails = rails or (lambda p, ex: Rail(p, ex, amplitude))
    n = len(ps)
    runs = [rails(p, ex) for ex in excitations for p in ps]
    sys_of = np.tile(np.arange(n), len(excitations))
    return plan_cases(systems, runs, sys_of, np.arange(len(runs)), DISTRIBUTION, sh)


def literal_per_mm(
    ps: Sequence[Parameters],
    s: Settings,
    heights: Sequence[float] | None = None,
    rails: RailsOf | None = None,
    amplitude: float = H_REF,
) -> np.ndarray:
    """The literal metric per mm of ``H`` [m/s² per mm], ``(len(EXCITATIONS), len(ps))``.

    ``heights``: the output height of each car (default ``s.height``); ``rails``: the
    planner's rail of a car on a rail model (:data:`RailsOf`; default ``Rail(p, excitation,
    amplitude)``: the model as ``s`` makes it, unilateral); ``amplitude``: the ``H`` [m] of the
    rails (the metric is divided by it).  One case planner (:func:`sim.cases.plan.plan_cases`,
    :func:`~sim.cases.plan.case_batch_metrics`): every case in one call of the engine interface.
    """
    heights = [s.height] * len(ps) if heights is None else list(heights)
    plan = _plan(ps, _systems(ps, heights, s), EXCITATIONS, rails, amplitude, s)
    m = case_batch_metrics(plan)
    return m.reshape(len(EXCITATIONS), len(ps)) / (amplitude * 1e3)


def _instrument_reduce(n0: int, fs: float):
    def reduce(y: np.ndarray) -> np.ndarray:
        w = wt.apply(y, fs, wt.WD)[:, n0:]
        out = np.empty((w.shape[0], 2))
        for i, row in enumerate(w):
            pp = mt.adjacent_peak_to_peak(row)
            out[i] = float(np.max(pp)), mt.a95_from_peak_to_peak(pp)
        return out

    return reduce


def instrument_per_mm(
    ps: Sequence[Parameters],
    s: Settings,
    heights: Sequence[float] | None = None,
    rails: RailsOf | None = None,
    amplitude: float = H_REF,
    excitations: Sequence[str] = EXCITATIONS,
) -> np.ndarray:
    """The instrument's ISO 18738-1 max and A95 per mm of ``H`` [m/s² per mm],
    ``(len(excitations), len(ps), 2)``; ``heights`` default ``-l2`` of each car;
    ``excitations`` the rail models (default all four); ``rails``, ``amplitude``: as
    :func:`literal_per_mm`.  The periodic start and the warm-up (:data:`WARMUP_S`) are the
    study's settings; each record is weighted and reduced by the planner's ``reduce``."""
    heights = [-p.l2 for p in ps] if heights is None else list(heights)
    sh = s.replace(initial_state="periodic", duration=s.duration + WARMUP_S)
    plan = _plan(ps, _systems(ps, heights, sh), excitations, rails, amplitude, sh)
    n0 = int(round(WARMUP_S * s.fs))
    m = case_batch_metrics(plan, reduce=_instrument_reduce(n0, s.fs))
    return m.reshape(len(excitations), len(ps), 2) / (amplitude * 1e3)


def limit_amplitudes(
    ps: Sequence[Parameters],
    s: Settings,
    literal_heights: Sequence[float] | None = None,
    floor_heights: Sequence[float] | None = None,
    rails: RailsOf | None = None,
    readings: tuple[str, ...] = ("literal", "instrument"),
    amplitude: float = H_REF,
) -> dict[str, list[dict[str, float]]]:
    """The limit amplitudes [mm] of each car: ``{"literal": [{model: mm}], "instrument":
    [{model: mm}]}`` (the instrument's governing one: the lower of its two limits); only the
    ``readings`` asked for."""
    out: dict[str, list[dict[str, float]]] = {}
    models = list(enumerate(EXCITATIONS))
    if "literal" in readings:
        lit = literal_per_mm(ps, s, literal_heights, rails, amplitude)
        out["literal"] = [{m: LIMIT / lit[k, j] for k, m in models} for j in range(len(ps))]
    if "instrument" in readings:
        ins = instrument_per_mm(ps, s, floor_heights, rails, amplitude)
        lim = GBT10058_LIMITS["horizontal"]
        out["instrument"] = [
            {m: min(lim["max"] / ins[k, j, 0], lim["a95"] / ins[k, j, 1]) for k, m in models}
            for j in range(len(ps))
        ]
    return out


def typical_factor(limits: dict[str, float], paper: dict[str, float]) -> float:
    """exp of the RMS of ln(ours / paper) over the rail models (1: a perfect match).

    >>> typical_factor({"a": 2.0, "b": 0.5}, {"a": 1.0, "b": 1.0})
    2.0
    """
    logs = [np.log(limits[m] / paper[m]) for m in paper]
    return float(np.exp(np.sqrt(np.mean(np.square(logs)))))


__all__ = [
    "LIMIT",
    "RailsOf",
    "instrument_per_mm",
    "limit_amplitudes",
    "literal_per_mm",
    "typical_factor",
]
