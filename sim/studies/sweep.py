"""Parameter sweeps behind Figs. 10-14: stream one metric per point, never whole time series.

A sweep varies one quantity of a case (the other ones fixed) and yields ``(value, metric)``
pairs as it goes, computed a chunk of points at a time through the engine interface
(:func:`sim.engines.dispatch.responses`, which takes the block engine and, for the literal
metric, its extremes only), planned by :mod:`sim.cases.plan`: a property of the car (k2,
load) as every rail model against the same cars, the speed and the spacing as a rail a point,
sampled together (:func:`sim.rails.rail_samples.sample_rails_many`); or, for an amplitude
sweep whose metric needs the whole record, a weighted batch (the unit rail's response
scaled: the superposition backend, :mod:`sim.engines.superposition`), so that memory stays at
a few records whatever the number of points.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from elevib.sim.cases.plan import Rail, case_batch_metrics, plan_cases
from elevib.sim.cases.run import (
    ResolutionWarning,
    Settings,
    case_inputs,
    case_metrics,
    case_system,
    case_systems,
    check_budget,
    check_case,
    initial_state,
    metric_rows,
    resolution_check,
)
from elevib.sim.engines.block import fill_modal_forms
from elevib.sim.engines.dispatch import Batch, responses
from elevib.sim.engines.solver import RECURRENCES, time_grid
from elevib.sim.model.params import Parameters
from elevib.sim.rails.envelope import STEPPED_MODELS

#: Amplitude sweeps of at least this many points take ``scipy.signal``'s faster ``lfilter`` for
#: their one recurrence (see :func:`sweep`).
LFILTER_POINTS = 750


@dataclass(frozen=True)
class Variable:
    """A quantity a sweep can vary.

    Attributes
    ----------
    name : str
        Key used on the command line and in results.
    unit : str
        Unit of the values the user gives (the paper's unit).
    scale : float
        Factor from that unit to SI.
    doc : str
        What changes, and how.
    quantity : str
        The row of :data:`elevib.sim.limits.RANGES` its values are checked against.
    """

    name: str
    unit: str
    scale: float
    doc: str
    quantity: str = "positive"


VARIABLES: dict[str, Variable] = {
    "amplitude": Variable(
        "amplitude", "mm", 1e-3, "excitation amplitude H (Fig. 10)", quantity="amplitude"
    ),
    "velocity": Variable(
        "velocity",
        "m/s",
        1.0,
        "running velocity v0; the rail's spatial period is fixed, so the "
        "excitation frequency is v0 / period (Fig. 11)",
        quantity="velocity",
    ),
    "load": Variable(
        "load",
        "kg",
        1.0,
        "passenger load; m0 = cabin and frame + load + 4 m_b (Fig. 12)",
        quantity="load",
    ),
    "spacing": Variable(
        "spacing",
        "m",
        1.0,
        "shoe spacing L = l1 + l2 with the centroid fixed, see Parameters.with_spacing (Fig. 13)",
        quantity="distance",
    ),
    "k2": Variable(
        "k2", "N/mm", 1e3, "guide-shoe spring stiffness k2 (Fig. 14)", quantity="stiffness"
    ),
}


def apply_variable(params: Parameters, variable: str, value_si: float) -> Parameters:
    """``params`` with ``variable`` set to ``value_si`` (SI; not for the amplitude)."""
    if variable == "velocity":
        return params.replace(v0=value_si)
    if variable == "load":
        return params.with_load(value_si)
    if variable == "spacing":
        return params.with_spacing(value_si)
    if variable == "k2":
        return params.replace(k2=value_si)
    raise ValueError(f"variable = {variable!r}: must be one of {', '.join(VARIABLES)}")


@dataclass(frozen=True)
class SweepPoint:
    """One point of a sweep: the value in the variable's unit and the metric [m/s^2]."""

    value: float
    metric: float


def _metrics(
    variable: str,
    values: list[float],
    excitations: list[str],
    distribution: str,
    amplitude: float,
    params: Parameters,
    settings: Settings,
    method: str,
) -> np.ndarray:
    """The metric of every value for each rail model, ``(len(excitations), len(values))``.

    A variable that changes the car only (k2, load) is planned as every model's rail against
    the same systems (:func:`sim.cases.plan.plan_cases`: one ``cross`` call of the engine, the
    systems, their eigen plans and weights made once, each model's rail one more input of the
    same products); the others run model by model (:func:`_metrics_one`).
    """
    if variable in ("k2", "load"):
        ps = _variants(params, variable, [v * VARIABLES[variable].scale for v in values])
        systems = _sweep_systems(ps, settings)
        rails = [Rail(params, ex, amplitude) for ex in excitations]  # one rail for every point
        n_s, n_r = len(systems), len(rails)
        plan = plan_cases(
            systems,
            rails,
            np.tile(np.arange(n_s), n_r),
            np.repeat(np.arange(n_r), n_s),
            distribution,
            settings,
        )
        return case_batch_metrics(plan).reshape(len(excitations), len(values))
    return np.stack(
        [
            _metrics_one(variable, values, ex, distribution, amplitude, params, settings, method)
            for ex in excitations
        ]
    )


def _metrics_one(
    variable: str,
    values: list[float],
    excitation: str,
    distribution: str,
    amplitude: float,
    params: Parameters,
    settings: Settings,
    method: str,
) -> np.ndarray:
    """The metric of every value for one rail model (amplitude, velocity, spacing), through
    the engine interface (an amplitude sweep: a weighted batch of the unit rail).

    Rails that the variable does not change are built once; the speed and the spacing are
    planned as a rail a point (:func:`sim.cases.plan.plan_cases` with ``together``: one system
    for velocity; the eigen-decompositions stacked in one call).  An amplitude only scales the
    unit-amplitude rails, so an amplitude sweep is one response and a superposition (its
    extremes scaled, or a weighted batch, :mod:`sim.engines.superposition`): the initial states of
    :class:`Settings` are all linear in the rails.
    """
    t = time_grid(settings.duration, settings.fs)

    def rows(y: np.ndarray) -> np.ndarray:
        return metric_rows(y, settings)

    scale = VARIABLES[variable].scale
    if variable == "amplitude" and settings.rise != "step" and excitation in STEPPED_MODELS:
        # The roller's envelope depends on H (its arc spans sqrt(2 r0 H - H^2)): the rails are
        # not H times one unit rail, so each amplitude runs its own rails.
        for v in values:
            check_case(excitation, distribution, v * scale)
        system = case_system(params, settings)
        _warn_resolution([system], settings)
        out = []
        for v in values:
            u, sampled = case_inputs(params, excitation, distribution, v * scale, settings)
            x0 = initial_state(system, u, params, excitation, settings)
            out.append(case_metrics([system], [sampled], t, x0[None, :], settings)[0])
        return np.array(out)
    if variable == "amplitude":
        for v in values:
            check_case(excitation, distribution, v * scale)
        system = case_system(params, settings)
        _warn_resolution([system], settings)
        u, sampled = case_inputs(params, excitation, distribution, 1.0, settings)
        x0 = initial_state(system, u, params, excitation, settings)
        c = np.asarray(values) * scale
        start = int(round(settings.skip * settings.fs))
        if settings.metric == "literal" and settings.weighting == "none" and start < t.size:
            # The unit response's max and min (the engine's extremes: no record formed), then
            # exact: rounding is monotone, so max_i c y_i is c max_i y_i (c >= 0; min if c < 0):
            # the peak-to-peak of each scaled response without forming it.
            unit = Batch.of(system, sampled, t, x0=x0[None, :], extremes=start)
            top, bottom = responses(unit)[0]
            hi, lo = c * top, c * bottom
            ptp = np.where(c >= 0.0, hi - lo, lo - hi)
            if np.all(np.isfinite(ptp)):  # else metric() says what is wrong
                return ptp
        scaled = Batch.of(system, sampled, t, x0=x0[None, :], method=method, weights=c[:, None])
        return responses(scaled, rows)  # the superposition backend: c times the unit response
    shared = case_system(params, settings) if variable == "velocity" else None  # else spacing
    ps = _variants(params, variable, [v * scale for v in values])
    if shared:
        systems, sys_of = [shared], np.zeros(len(ps), np.int64)
        _warn_resolution([shared], settings)
    else:
        systems, sys_of = _sweep_systems(ps, settings), np.arange(len(ps))
    rails = [Rail(p, excitation, amplitude) for p in ps]  # a rail a point
    plan = plan_cases(
        systems, rails, sys_of, np.arange(len(ps)), distribution, settings, together=True
    )
    return case_batch_metrics(plan)


def _variants(params: Parameters, variable: str, values_si: list[float]) -> list[Parameters]:
    """:func:`apply_variable` of every value, checking per value only what changes.

    The fields a value changes are those that :meth:`Parameters.replace` receives from
    :func:`apply_variable` (run on a stand-in that records them); they go to
    :meth:`Parameters.replace_checking_changes`, which checks them and the relations between
    fields, and copies the others from ``params`` (validated once, when it was made).
    """
    return [
        params.replace_checking_changes(**apply_variable(_Recorder(params), variable, v))
        for v in values_si
    ]


class _Recorder:
    """Stands in for a :class:`Parameters` in its own methods: reads its fields and returns the
    changes given to :meth:`~Parameters.replace` instead of a new instance."""

    def __init__(self, params: Parameters) -> None:
        self._params = params

    def __getattr__(self, name: str):
        return getattr(self._params, name)  # fields and derived quantities alike

    def replace(self, **changes: float) -> dict[str, float]:
        return changes  # checked by Parameters.replace_checking_changes

    with_load = Parameters.with_load
    with_spacing = Parameters.with_spacing


#: The systems of the last sweep that built them, ``[key, systems, messages]``: the next sweep
#: over the same parameter sets (Fig. 14 sweeps k2 once per rail model) takes them, with their
#: eigen-decompositions and plans, instead of building them again.
_LAST_SYSTEMS: list = []


def _sweep_systems(ps: list[Parameters], settings: Settings) -> list:
    """:func:`case_systems` of ``ps`` with their modal forms (one stacked call), resolution
    warnings issued; the last sweep's systems when it had the same parameters, height and fs."""
    key = (settings.height, settings.fs, [p.kernel_args() for p in ps])
    if not (_LAST_SYSTEMS and _LAST_SYSTEMS[0] == key):  # exact: the very same floats
        systems = case_systems(ps, settings)
        fill_modal_forms(systems)  # every eigen-decomposition in one stacked call
        _LAST_SYSTEMS[:] = [key, systems, _resolution_messages(systems, settings)]
    for msg in _LAST_SYSTEMS[2]:
        warnings.warn(msg, ResolutionWarning, stacklevel=4)
    return _LAST_SYSTEMS[1]


def _resolution_messages(systems: list, settings: Settings) -> list[str]:
    """The messages of :func:`resolution_check` of the distinct systems, in order; a system
    none of whose modes (visible or not) needs more than ``fs`` is skipped (it has none)."""
    from elevib.sim.cases.run import SAMPLES_PER_PERIOD

    seen: dict[str, None] = {}
    for sys_ in {id(s): s for s in systems}.values():
        f_max = float(np.max(np.abs(sys_.modal.lam.imag))) / (2 * np.pi)
        if settings.fs < SAMPLES_PER_PERIOD * f_max:  # the test resolution_check makes per mode
            seen.update(dict.fromkeys(resolution_check(sys_, settings.fs)))
    return list(seen)


def _warn_resolution(systems: list, settings: Settings) -> None:
    for msg in _resolution_messages(systems, settings):
        warnings.warn(msg, ResolutionWarning, stacklevel=3)


def _resolve_method(method: str, n: int) -> str:
    if method == "auto":
        # By the sweep alone (not by what the process happens to have imported): the same call
        # gives the same bits in any process.
        return "lfilter" if n >= LFILTER_POINTS else "lapack"
    if method not in RECURRENCES:
        raise ValueError(
            f"method must be 'auto' or one of {', '.join(RECURRENCES)}, got {method!r}"
        )
    return method


def _prepare(variable, values, excitations, distribution, amplitude, params, settings):
    if variable not in VARIABLES:
        raise ValueError(f"variable = {variable!r}: must be one of {', '.join(VARIABLES)}")
    if params is None:
        from elevib.sim.model.params import load_parameters

        params = load_parameters()
    settings = settings or Settings()
    for excitation in excitations:
        check_case(excitation, distribution, amplitude)
        check_budget(params, excitation, settings)
    vals = [float(v) for v in values]
    for v in vals:
        if not np.isfinite(v):
            raise ValueError(f"{variable} value {v!r}: must be finite")
    return vals, params, settings


def sweep(
    variable: str,
    values: Iterable[float],
    excitation: str = "stepped",
    distribution: str = "unilateral",
    amplitude: float = 1e-3,
    params: Parameters | None = None,
    settings: Settings | None = None,
    progress: Callable[[int], None] | None = None,
    method: str = "auto",
    chunk: int = 16,
) -> Iterator[SweepPoint]:
    """Vary one quantity and stream the cabin's peak-to-peak metric.

    Parameters
    ----------
    variable : {"amplitude", "velocity", "load", "spacing", "k2"}
        What to vary (:data:`VARIABLES`).
    values : iterable of float
        Values in the variable's unit (mm, m/s, kg, m, N/mm).
    excitation, distribution, amplitude :
        The fixed part of the case (amplitude in m; ignored for an amplitude sweep).
    params : Parameters, optional
        Default: Table 1.
    settings : Settings, optional
        Record and metric choices.
    progress : callable, optional
        Called with the number of points done before each point is yielded.
    method : {"auto", "lapack", "lfilter"}
        The recurrences' algorithm for the one response of an amplitude sweep whose metric
        needs the whole record (weighted or windowed); every other sweep, and the literal metric
        of an amplitude sweep, run on the block engine (:mod:`sim.engines.block`), which has no
        such choice.  ``"auto"`` takes ``"lfilter"`` when the sweep has at least
        :data:`LFILTER_POINTS` points, else ``"lapack"`` (by the sweep alone: the same bits in any
        process).
    chunk : int
        Points computed together (on the block engine) before they are yielded; memory stays at a
        few records whatever the number of points.

    Yields
    ------
    SweepPoint
    """
    vals, params, settings = _prepare(
        variable, values, [excitation], distribution, amplitude, params, settings
    )
    method = _resolve_method(method, len(vals))
    done = 0
    for i in range(0, len(vals), chunk):
        part = vals[i : i + chunk]
        m = _metrics(
            variable, part, [excitation], distribution, amplitude, params, settings, method
        )
        for v, mv in zip(part, m[0], strict=True):
            done += 1
            if progress is not None:
                progress(done)
            yield SweepPoint(v, float(mv))


def sweep_array(
    variable: str,
    values: Iterable[float],
    excitation: str = "stepped",
    distribution: str = "unilateral",
    amplitude: float = 1e-3,
    params: Parameters | None = None,
    settings: Settings | None = None,
    method: str = "auto",
) -> np.ndarray:
    """The metrics of :func:`sweep` as an array (same order as ``values``), in one batch."""
    return sweep_arrays(
        variable, values, [excitation], distribution, amplitude, params, settings, method
    )[0]


def sweep_arrays(
    variable: str,
    values: Iterable[float],
    excitations: Sequence[str],
    distribution: str = "unilateral",
    amplitude: float = 1e-3,
    params: Parameters | None = None,
    settings: Settings | None = None,
    method: str = "auto",
) -> np.ndarray:
    """:func:`sweep_array` of several rail models over the same values, ``(models, values)``.

    The numbers of one :func:`sweep_array` a model; a variable that changes the car only (k2,
    load: Fig. 14 sweeps k2 once a model) is computed for all the models in one call of the
    block engine (the systems, eigen plans and weights once, each model's rail one more input).

    Examples
    --------
    >>> from elevib.sim.cases.run import Settings
    >>> s = Settings(duration=2.0)
    >>> both = sweep_arrays("k2", [80.0, 120.0], ["stepped", "pulsed"], settings=s)
    >>> one = sweep_array("k2", [80.0, 120.0], excitation="pulsed", settings=s)
    >>> bool(np.allclose(both[1], one, rtol=1e-12))
    True
    """
    excitations = list(excitations)
    vals, params, settings = _prepare(
        variable, values, excitations, distribution, amplitude, params, settings
    )
    # The engine by the number of points of one model's sweep: the bits of sweep_array.
    method = _resolve_method(method, len(vals))
    return _metrics(variable, vals, excitations, distribution, amplitude, params, settings, method)
